#include "tests/sparse-orb/textured_image.h"

#include <opencv2/imgproc.hpp>

namespace slamperf::sparse_orb::test {

cv::Mat textured_image(int width, int height, uint64_t seed, double contrast) {
  cv::RNG rng(seed);
  cv::Mat small(height / 16 + 1, width / 16 + 1, CV_8UC1);
  rng.fill(small, cv::RNG::UNIFORM, 60, 196);
  cv::Mat img;
  cv::resize(small, img, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
  const int shapes = width * height / 300;
  for (int i = 0; i < shapes; ++i) {
    const cv::Point c(rng.uniform(0, width), rng.uniform(0, height));
    const int size = rng.uniform(3, 18);
    const cv::Scalar grey(rng.uniform(0, 256));
    if (i % 2)
      cv::rectangle(img, c, c + cv::Point(size, rng.uniform(3, 18)), grey, cv::FILLED);
    else
      cv::circle(img, c, size / 2 + 1, grey, cv::FILLED, cv::LINE_AA);
  }
  if (contrast != 1.0) img.convertTo(img, CV_8UC1, contrast, 128 * (1 - contrast));
  return img;
}

}  // namespace slamperf::sparse_orb::test
