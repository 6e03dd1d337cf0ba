#include "algorithms/common/opencl/cl_runtime.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <stdexcept>
#include <vector>

namespace slamperf::opencl {

namespace {

const char* error_name(cl_int e) {
  switch (e) {
    case CL_DEVICE_NOT_FOUND: return "CL_DEVICE_NOT_FOUND";
    case CL_DEVICE_NOT_AVAILABLE: return "CL_DEVICE_NOT_AVAILABLE";
    case CL_MEM_OBJECT_ALLOCATION_FAILURE: return "CL_MEM_OBJECT_ALLOCATION_FAILURE";
    case CL_OUT_OF_RESOURCES: return "CL_OUT_OF_RESOURCES";
    case CL_OUT_OF_HOST_MEMORY: return "CL_OUT_OF_HOST_MEMORY";
    case CL_BUILD_PROGRAM_FAILURE: return "CL_BUILD_PROGRAM_FAILURE";
    case CL_INVALID_VALUE: return "CL_INVALID_VALUE";
    case CL_INVALID_KERNEL_NAME: return "CL_INVALID_KERNEL_NAME";
    case CL_INVALID_KERNEL_ARGS: return "CL_INVALID_KERNEL_ARGS";
    case CL_INVALID_ARG_SIZE: return "CL_INVALID_ARG_SIZE";
    case CL_INVALID_ARG_VALUE: return "CL_INVALID_ARG_VALUE";
    case CL_INVALID_WORK_GROUP_SIZE: return "CL_INVALID_WORK_GROUP_SIZE";
    case CL_INVALID_BUFFER_SIZE: return "CL_INVALID_BUFFER_SIZE";
    case CL_PLATFORM_NOT_FOUND_KHR: return "CL_PLATFORM_NOT_FOUND_KHR";
    default: return "OpenCL error";
  }
}

std::string platform_info(cl_platform_id p, cl_platform_info what) {
  size_t n = 0;
  clGetPlatformInfo(p, what, 0, nullptr, &n);
  std::string s(n, '\0');
  clGetPlatformInfo(p, what, n, s.data(), nullptr);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

std::string device_info(cl_device_id d, cl_device_info what) {
  size_t n = 0;
  clGetDeviceInfo(d, what, 0, nullptr, &n);
  std::string s(n, '\0');
  clGetDeviceInfo(d, what, n, s.data(), nullptr);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// An index ("1") selects by position, anything else by case-insensitive substring.
bool matches(const std::string& choice, size_t index, const std::string& name) {
  if (choice.empty()) return true;
  if (std::all_of(choice.begin(), choice.end(), [](unsigned char c) { return std::isdigit(c); }))
    return std::stoul(choice) == index;
  return lower(name).find(lower(choice)) != std::string::npos;
}

}  // namespace

void check(cl_int err, const char* what) {
  if (err != CL_SUCCESS)
    throw std::runtime_error(std::string(what) + ": " + error_name(err) + " (" + std::to_string(err) + ")");
}

void wait_and_release(cl_event event, const char* what) {
  const cl_int err = clWaitForEvents(1, &event);
  clReleaseEvent(event);
  check(err, what);
}

SelectedDevice select_device(const DeviceChoice& choice) {
  cl_uint count = 0;
  const cl_int err = clGetPlatformIDs(0, nullptr, &count);
  if (err == CL_PLATFORM_NOT_FOUND_KHR || count == 0)
    throw std::runtime_error(
        "no OpenCL platform found (install an ICD such as pocl-opencl-icd, or check "
        "/etc/OpenCL/vendors and OCL_ICD_VENDORS)");
  check(err, "clGetPlatformIDs");
  std::vector<cl_platform_id> platforms(count);
  check(clGetPlatformIDs(count, platforms.data(), nullptr), "clGetPlatformIDs");
  std::string seen;
  for (size_t p = 0; p < platforms.size(); ++p) {
    const std::string pname = platform_info(platforms[p], CL_PLATFORM_NAME);
    cl_uint ndev = 0;
    if (clGetDeviceIDs(platforms[p], CL_DEVICE_TYPE_ALL, 0, nullptr, &ndev) != CL_SUCCESS) ndev = 0;
    std::vector<cl_device_id> devices(ndev);
    if (ndev) clGetDeviceIDs(platforms[p], CL_DEVICE_TYPE_ALL, ndev, devices.data(), nullptr);
    for (size_t d = 0; d < devices.size(); ++d) {
      const std::string dname = device_info(devices[d], CL_DEVICE_NAME);
      seen += (seen.empty() ? "" : "; ") + std::to_string(p) + ":" + pname + " / " + std::to_string(d) + ":" + dname;
      if (matches(choice.platform, p, pname) && matches(choice.device, d, dname))
        return {platforms[p], devices[d], pname + " / " + dname + " (" + device_info(devices[d], CL_DEVICE_VERSION) + ")"};
    }
  }
  throw std::runtime_error("no OpenCL device matches opencl-platform='" + choice.platform + "' opencl-device='" +
                           choice.device + "' (available: " + (seen.empty() ? "none" : seen) + ")");
}

Runtime::Runtime(const SelectedDevice& device, const std::string& source, const std::string& options)
    : device_(device.device) {
  cl_int err = CL_SUCCESS;
  context_ = clCreateContext(nullptr, 1, &device_, nullptr, nullptr, &err);
  check(err, "clCreateContext");
  queue_ = clCreateCommandQueue(context_, device_, 0, &err);
  check(err, "clCreateCommandQueue");
  const char* src = source.c_str();
  const size_t len = source.size();
  program_ = clCreateProgramWithSource(context_, 1, &src, &len, &err);
  check(err, "clCreateProgramWithSource");
  const auto t0 = std::chrono::steady_clock::now();
  const std::string build_options = "-cl-std=CL1.2" + (options.empty() ? "" : " " + options);
  err = clBuildProgram(program_, 1, &device_, build_options.c_str(), nullptr, nullptr);
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (err != CL_SUCCESS) {
    size_t n = 0;
    clGetProgramBuildInfo(program_, device_, CL_PROGRAM_BUILD_LOG, 0, nullptr, &n);
    std::string log(n, '\0');
    clGetProgramBuildInfo(program_, device_, CL_PROGRAM_BUILD_LOG, n, log.data(), nullptr);
    throw std::runtime_error("building the OpenCL kernels failed (" + std::string(error_name(err)) +
                             "); build log:\n" + log);
  }
}

Runtime::~Runtime() {
  if (program_) clReleaseProgram(program_);
  if (queue_) clReleaseCommandQueue(queue_);
  if (context_) clReleaseContext(context_);
}

cl_kernel Runtime::create_kernel(const char* name) const {
  cl_int err = CL_SUCCESS;
  cl_kernel k = clCreateKernel(program_, name, &err);
  check(err, name);
  return k;
}

cl_mem Runtime::create_buffer(size_t bytes, cl_mem_flags flags) const {
  cl_int err = CL_SUCCESS;
  cl_mem m = clCreateBuffer(context_, flags, bytes, nullptr, &err);
  check(err, "clCreateBuffer");
  return m;
}

}  // namespace slamperf::opencl
