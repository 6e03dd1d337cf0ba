/* The C interface of the optional image codec module (opencv_codecs/), loaded with dlopen by
 * image_codec_module.cpp only when a file is neither PNG nor JPEG (BMP, TIFF, PNM, ...). */
#ifndef SLAMPERF_IMAGE_CODEC_MODULE_ABI_H
#define SLAMPERF_IMAGE_CODEC_MODULE_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SLAMPERF_IMAGE_CODEC_MODULE_FILE "libslamperf_opencv_codecs.so"

/* A decoded image in imread(IMREAD_UNCHANGED)'s layout: colour channels in B, G, R order. */
typedef struct slamperf_decoded_image {
  uint32_t width, height;
  int bits;         /* 8, 16, or 0 for anything else */
  int channels;
  size_t step;      /* bytes per row */
  const uint8_t* data;
  void* owner;      /* the module's, released by slamperf_codec_release */
} slamperf_decoded_image;

/* 0 and `image` filled on success; non-zero when the file cannot be decoded. */
int slamperf_codec_decode(const char* path, slamperf_decoded_image* image);
void slamperf_codec_release(slamperf_decoded_image* image);

#ifdef __cplusplus
}
#endif
#endif
