// The optional codec module: every format OpenCV's imgcodecs reads, for the few files the
// runner's own PNG and JPEG readers do not take. Only `convert` ever loads it.
#include <opencv2/imgcodecs.hpp>

#include "runner/convert/image_codec_module_abi.h"

extern "C" __attribute__((visibility("default"))) int slamperf_codec_decode(const char* path,
                                                                            slamperf_decoded_image* image) try {
  auto* mat = new cv::Mat(cv::imread(path, cv::IMREAD_UNCHANGED));
  if (mat->empty()) {
    delete mat;
    return 1;
  }
  image->width = static_cast<uint32_t>(mat->cols);
  image->height = static_cast<uint32_t>(mat->rows);
  image->bits = mat->depth() == CV_8U ? 8 : mat->depth() == CV_16U ? 16 : 0;
  image->channels = mat->channels();
  image->step = mat->step[0];
  image->data = mat->data;
  image->owner = mat;
  return 0;
} catch (...) {
  return 1;
}

extern "C" __attribute__((visibility("default"))) void slamperf_codec_release(slamperf_decoded_image* image) {
  delete static_cast<cv::Mat*>(image->owner);
  image->owner = nullptr;
  image->data = nullptr;
}
