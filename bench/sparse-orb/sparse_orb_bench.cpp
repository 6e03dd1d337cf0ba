// sparse_orb_bench: ORB extraction time per frame, one thread. sparse-orb's CPU extractor
// against cv::ORB with the same feature count, levels and scale (the baseline), and the OpenCL
// extractor (where built and a device exists) against the CPU one, all on the same images in
// the same run, taking turns so that a slower minute of the machine hits all of them.
#include "orb_extractor.h"
#include "tests/sparse-orb/textured_image.h"
#ifdef SLAMPERF_BENCH_HAVE_OPENCL
#include "opencl_extractor.h"
#endif

#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace slamperf::sparse_orb;

struct Candidate {
  std::string name;
  std::function<size_t(const cv::Mat&)> extract;  // returns the number of features
  std::vector<double> round_ms;                   // wall-clock ms per frame, one entry per round
  std::vector<double> round_cpu_ms;               // the calling thread's CPU ms per frame
  size_t features = 0;
};

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

int usage(const char* why) {
  std::fprintf(stderr,
               "sparse_orb_bench: %s\nusage: sparse_orb_bench [--features N] [--rounds R] [--frames F] "
               "[--image PNG]...\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int features = 1000, rounds = 7, frames = 8;
  std::vector<std::string> image_files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--features" && has_value) features = std::atoi(argv[++i]);
    else if (a == "--rounds" && has_value) rounds = std::atoi(argv[++i]);
    else if (a == "--frames" && has_value) frames = std::atoi(argv[++i]);
    else if (a == "--image" && has_value) image_files.emplace_back(argv[++i]);
    else return usage(("unknown or incomplete option '" + a + "'").c_str());
  }
  if (features < 50 || rounds < 1 || frames < 1) return usage("--features must be >= 50, --rounds and --frames >= 1");
  cv::setNumThreads(1);  // one core: OpenCV's own primitives must not fan out either

  std::vector<cv::Mat> images;
  for (const std::string& f : image_files) {
    cv::Mat img = cv::imread(f, cv::IMREAD_GRAYSCALE);
    if (img.empty()) {
      std::fprintf(stderr, "sparse_orb_bench: cannot read '%s' as an image\n", f.c_str());
      return 2;
    }
    if (img.size() != cv::Size(640, 480)) cv::resize(img, img, cv::Size(640, 480));
    images.push_back(img);
  }
  for (int s = 0; static_cast<int>(images.size()) < frames; ++s)
    images.push_back(slamperf::sparse_orb::test::textured_image(640, 480, 100 + static_cast<uint64_t>(s)));

  ExtractorConfig config;
  config.features = features;
  std::vector<Candidate> candidates;
  auto cpu = std::make_shared<OrbExtractor>(config, 640, 480);
  auto cpu_out = std::make_shared<Features>();
  candidates.push_back({"sparse-orb (cpu)", [cpu, cpu_out](const cv::Mat& img) {
                          cpu->extract(img, *cpu_out);
                          return cpu_out->keys.size();
                        }, {}, {}, 0});
  auto orb = cv::ORB::create(features, static_cast<float>(config.scale_factor), config.levels, kEdgeThreshold, 0, 2,
                             cv::ORB::FAST_SCORE, 31, config.fast_threshold);
  auto orb_keys = std::make_shared<std::vector<cv::KeyPoint>>();
  auto orb_desc = std::make_shared<cv::Mat>();
  candidates.push_back({"cv::ORB", [orb, orb_keys, orb_desc](const cv::Mat& img) {
                          orb->detectAndCompute(img, cv::noArray(), *orb_keys, *orb_desc);
                          return orb_keys->size();
                        }, {}, {}, 0});
#ifdef SLAMPERF_BENCH_HAVE_OPENCL
  try {
    auto cl = std::make_shared<OpenclExtractor>(config, 640, 480, slamperf::opencl::DeviceChoice{});
    auto cl_out = std::make_shared<Features>();
    std::printf("OpenCL device: %s\n", cl->describe().c_str());
    candidates.push_back({"sparse-orb-opencl", [cl, cl_out](const cv::Mat& img) {
                            cl->extract(img, *cl_out);
                            return cl_out->keys.size();
                          }, {}, {}, 0});
  } catch (const std::exception& e) {
    std::printf("sparse-orb-opencl skipped: %s\n", e.what());
  }
#endif

  for (Candidate& c : candidates) c.extract(images[0]);  // warm-up: caches, lazy allocations, kernels
  for (int r = 0; r < rounds; ++r) {
    for (Candidate& c : candidates) {
      size_t n = 0;
      const double cpu0 = thread_cpu_ms();
      const auto t0 = std::chrono::steady_clock::now();
      for (const cv::Mat& img : images) n += c.extract(img);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      c.round_ms.push_back(ms / static_cast<double>(images.size()));
      c.round_cpu_ms.push_back((thread_cpu_ms() - cpu0) / static_cast<double>(images.size()));
      c.features = n / images.size();
    }
  }
  std::printf("ORB extraction, 640x480, %d features wanted, %zu images x %d rounds, one thread (median round)\n",
              features, images.size(), rounds);
  for (const Candidate& c : candidates) {
    const auto [lo, hi] = std::minmax_element(c.round_ms.begin(), c.round_ms.end());
    std::printf("  %-20s %7.2f ms/frame (%.2f-%.2f)  thread cpu %6.2f ms  %5zu features  %6.1f fps\n",
                c.name.c_str(), median(c.round_ms), *lo, *hi, median(c.round_cpu_ms), c.features,
                1000.0 / median(c.round_ms));
  }
  const double cpu_ms = median(candidates[0].round_ms);
  std::printf("sparse-orb (cpu) vs cv::ORB: %.2fx the time (goal for sparse-orb: <= 6 ms/frame)\n",
              cpu_ms / median(candidates[1].round_ms));
  if (candidates.size() > 2)
    std::printf("sparse-orb-opencl vs sparse-orb (cpu): %.2fx the time, fps ratio %.2f (goal: within 1.5x)\n",
                median(candidates[2].round_ms) / cpu_ms, cpu_ms / median(candidates[2].round_ms));
  return 0;
}
