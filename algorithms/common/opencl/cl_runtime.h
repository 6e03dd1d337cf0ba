// OpenCL plumbing shared by the OpenCL plugins: platform/device selection by index or name substring,
// program build with the build log on failure, and owning handles for buffers and kernels.
#pragma once

#ifndef CL_TARGET_OPENCL_VERSION
#define CL_TARGET_OPENCL_VERSION 120
#endif
#include <CL/cl.h>

// From cl_khr_icd (cl_ext.h): what the ICD loader returns when no vendor is installed.
#ifndef CL_PLATFORM_NOT_FOUND_KHR
#define CL_PLATFORM_NOT_FOUND_KHR -1001
#endif

#include <cstddef>
#include <string>

namespace slamperf::opencl {

// Throws std::runtime_error("<what>: <CL error name> (<code>)") unless err == CL_SUCCESS.
void check(cl_int err, const char* what);
// Waits for `event` (a command queued without blocking), releases it, then check()s the wait.
void wait_and_release(cl_event event, const char* what);

struct DeviceChoice {
  std::string platform;  // index ("0") or case-insensitive name substring; empty = any
  std::string device;    // same, within the chosen platform(s)
};

// The first device matching `choice`; throws a one-line error listing what exists when none
// matches, and a clear error when there is no OpenCL platform at all.
struct SelectedDevice {
  cl_platform_id platform = nullptr;
  cl_device_id device = nullptr;
  std::string description;  // "<platform> / <device> (<version>)"
};
SelectedDevice select_device(const DeviceChoice& choice);

// Owns a context, queue and program; kernels are built once here.
class Runtime {
 public:
  // `options`: added to the build options (-cl-std=CL1.2).
  Runtime(const SelectedDevice& device, const std::string& source, const std::string& options = "");
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  cl_context context() const { return context_; }
  cl_command_queue queue() const { return queue_; }
  cl_device_id device() const { return device_; }
  cl_kernel create_kernel(const char* name) const;
  cl_mem create_buffer(size_t bytes, cl_mem_flags flags = CL_MEM_READ_WRITE) const;
  double build_seconds() const { return build_seconds_; }

 private:
  cl_device_id device_;
  cl_context context_ = nullptr;
  cl_command_queue queue_ = nullptr;
  cl_program program_ = nullptr;
  double build_seconds_ = 0;
};

// Global size rounded up to a multiple of the work-group size (no non-uniform groups).
inline size_t padded(size_t global, size_t local) { return (global + local - 1) / local * local; }

}  // namespace slamperf::opencl
