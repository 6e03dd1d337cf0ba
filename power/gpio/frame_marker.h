// GPIO frame markers: a line raised at frame start and lowered at frame end, so an external
// meter (Joulescope, Monsoon, Otii) that records the line can be aligned with frames
// (docs/power.md, external meters). Behind an interface: libgpiod 1.6 on boards, a fake in tests.
#pragma once

#include <memory>
#include <string>

namespace slamperf::power {

class FrameMarker {
 public:
  virtual ~FrameMarker() = default;
  // Hot path: one ioctl; must not allocate or throw.
  virtual void set(bool high) = 0;
  virtual std::string description() const = 0;
};

struct GpioLine {
  std::string chip;  // "gpiochip0" or "/dev/gpiochip0"
  unsigned offset = 0;
};

// "gpiochip0:17" or "0:17"; throws UsageError naming --gpio-marker.
GpioLine parse_gpio_line(const std::string& text);

// Requests the line as an output, low. Throws UserError with the chip/line and errno text
// (no such chip, busy, permission) or when slamperf was built without libgpiod.
std::unique_ptr<FrameMarker> open_gpio_marker(const GpioLine& line);

}  // namespace slamperf::power
