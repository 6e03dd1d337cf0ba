// FrameMarker over libgpiod 1.6 (the 1.x C API; 2.x is incompatible).
#include <cerrno>
#include <cstring>

#include "power/gpio/frame_marker.h"
#include "runner/common/error.h"

#if SLAMPERF_HAVE_GPIOD
#include <gpiod.h>
#endif

namespace slamperf::power {

GpioLine parse_gpio_line(const std::string& text) {
  auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw UsageError("--gpio-marker " + text + ": expected CHIP:LINE, e.g. gpiochip0:17");
  GpioLine l;
  l.chip = text.substr(0, colon);
  try {
    size_t used = 0;
    long v = std::stol(text.substr(colon + 1), &used);
    if (used != text.size() - colon - 1 || v < 0) throw std::invalid_argument("offset");
    l.offset = static_cast<unsigned>(v);
  } catch (const std::logic_error&) {
    throw UsageError("--gpio-marker " + text + ": line must be a non-negative number");
  }
  if (l.chip.find_first_not_of("0123456789") == std::string::npos) l.chip = "gpiochip" + l.chip;
  return l;
}

#if SLAMPERF_HAVE_GPIOD
namespace {

class GpiodFrameMarker final : public FrameMarker {
 public:
  GpiodFrameMarker(gpiod_chip* chip, gpiod_line* line, std::string what)
      : chip_(chip), line_(line), what_(std::move(what)) {}
  ~GpiodFrameMarker() override {
    gpiod_line_set_value(line_, 0);
    gpiod_line_release(line_);
    gpiod_chip_close(chip_);
  }
  void set(bool high) override { gpiod_line_set_value(line_, high ? 1 : 0); }
  std::string description() const override { return what_; }

 private:
  gpiod_chip* chip_;
  gpiod_line* line_;
  std::string what_;
};

}  // namespace

std::unique_ptr<FrameMarker> open_gpio_marker(const GpioLine& l) {
  const std::string what = l.chip + ":" + std::to_string(l.offset);
  gpiod_chip* chip = l.chip.find('/') != std::string::npos ? gpiod_chip_open(l.chip.c_str())
                                                           : gpiod_chip_open_by_name(l.chip.c_str());
  if (!chip) throw UserError("--gpio-marker " + what + ": cannot open chip: " + std::strerror(errno));
  gpiod_line* line = gpiod_chip_get_line(chip, l.offset);
  if (!line) {
    const int err = errno;
    gpiod_chip_close(chip);
    throw UserError("--gpio-marker " + what + ": no such line: " + std::strerror(err));
  }
  if (gpiod_line_request_output(line, "slamperf-frame", 0) != 0) {
    const int err = errno;
    gpiod_chip_close(chip);
    throw UserError("--gpio-marker " + what + ": cannot request line as output: " + std::strerror(err));
  }
  return std::make_unique<GpiodFrameMarker>(chip, line, what + " (libgpiod " + gpiod_version_string() + ")");
}
#else
std::unique_ptr<FrameMarker> open_gpio_marker(const GpioLine& l) {
  throw UserError("--gpio-marker " + l.chip + ":" + std::to_string(l.offset) +
                  ": slamperf was built without libgpiod (libgpiod-dev)");
}
#endif

}  // namespace slamperf::power
