#include "runner/dataset/codec.h"

#include <lz4.h>
#include <lz4hc.h>
#include <zstd.h>

#include <climits>
#include <cstring>
#include <memory>
#include <string>

#include "runner/common/error.h"

namespace slamperf::dataset {
namespace {

struct DCtxDeleter {
  void operator()(ZSTD_DCtx* c) const { ZSTD_freeDCtx(c); }
};
struct CCtxDeleter {
  void operator()(ZSTD_CCtx* c) const { ZSTD_freeCCtx(c); }
};

// One context per thread, created once: ZSTD_decompress() would allocate one per frame.
ZSTD_DCtx* thread_dctx() {
  thread_local std::unique_ptr<ZSTD_DCtx, DCtxDeleter> ctx(ZSTD_createDCtx());
  return ctx.get();
}
ZSTD_CCtx* thread_cctx() {
  thread_local std::unique_ptr<ZSTD_CCtx, CCtxDeleter> ctx(ZSTD_createCCtx());
  return ctx.get();
}

void compress_lz4(int level, std::span<const uint8_t> raw, std::vector<uint8_t>& out) {
  if (raw.size() > static_cast<size_t>(LZ4_MAX_INPUT_SIZE))
    throw UserError("lz4: frame of " + std::to_string(raw.size()) + " bytes is too large for lz4; use zstd");
  if (level < 0 || level > LZ4HC_CLEVEL_MAX)
    throw UserError("lz4: compression level " + std::to_string(level) + " out of range 0.." +
                    std::to_string(LZ4HC_CLEVEL_MAX));
  const int src_size = static_cast<int>(raw.size());
  out.resize(static_cast<size_t>(LZ4_compressBound(src_size)));
  const char* src = reinterpret_cast<const char*>(raw.data());
  char* dst = reinterpret_cast<char*>(out.data());
  int n = level == 0 ? LZ4_compress_default(src, dst, src_size, static_cast<int>(out.size()))
                     : LZ4_compress_HC(src, dst, src_size, static_cast<int>(out.size()), level);
  SLAMPERF_CHECK(n > 0 || raw.empty());
  out.resize(static_cast<size_t>(n));
}

void compress_zstd(int level, std::span<const uint8_t> raw, std::vector<uint8_t>& out) {
  if (level == 0) level = kZstdDefaultLevel;
  if (level < ZSTD_minCLevel() || level > ZSTD_maxCLevel())
    throw UserError("zstd: compression level " + std::to_string(level) + " out of range " +
                    std::to_string(ZSTD_minCLevel()) + ".." + std::to_string(ZSTD_maxCLevel()));
  out.resize(ZSTD_compressBound(raw.size()));
  size_t n = ZSTD_compressCCtx(thread_cctx(), out.data(), out.size(), raw.data(), raw.size(), level);
  SLAMPERF_CHECK(!ZSTD_isError(n));
  out.resize(n);
}

}  // namespace

void compress(Compression codec, int level, std::span<const uint8_t> raw, std::vector<uint8_t>& out) {
  switch (codec) {
    case Compression::None:
      out.assign(raw.begin(), raw.end());
      return;
    case Compression::Lz4:
      compress_lz4(level, raw, out);
      return;
    case Compression::Zstd:
      compress_zstd(level, raw, out);
      return;
  }
  SLAMPERF_CHECK(!"unknown compression");
}

bool decompress(Compression codec, std::span<const uint8_t> stored, std::span<uint8_t> out) {
  switch (codec) {
    case Compression::None:
      if (stored.size() != out.size()) return false;
      if (!out.empty()) std::memcpy(out.data(), stored.data(), out.size());
      return true;
    case Compression::Lz4: {
      if (stored.size() > INT_MAX || out.size() > INT_MAX) return false;
      int n = LZ4_decompress_safe(reinterpret_cast<const char*>(stored.data()),
                                  reinterpret_cast<char*>(out.data()), static_cast<int>(stored.size()),
                                  static_cast<int>(out.size()));
      return n >= 0 && static_cast<size_t>(n) == out.size();
    }
    case Compression::Zstd: {
      size_t n = ZSTD_decompressDCtx(thread_dctx(), out.data(), out.size(), stored.data(), stored.size());
      return !ZSTD_isError(n) && n == out.size();
    }
  }
  return false;
}

}  // namespace slamperf::dataset
