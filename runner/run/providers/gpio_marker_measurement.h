// `run --gpio-marker CHIP:LINE`: the line is high during every frame's timed window, for an
// external power meter (slamperf power import).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "power/gpio/frame_marker.h"
#include "runner/run/providers/provider_table.h"

namespace slamperf::run {

class GpioMarkerMeasurement final : public Measurement {
 public:
  // marker_factory: a fake line instead of libgpiod (tests); empty for libgpiod.
  explicit GpioMarkerMeasurement(std::string line,
                                 std::function<std::unique_ptr<power::FrameMarker>(const power::GpioLine&)>
                                     marker_factory = {});

  std::string name() const override { return "gpio_marker"; }
  void begin_run(const RunInfo& info) override;
  void child_frame_begin() override { marker_->set(true); }
  void child_frame_end(std::span<int64_t>) override { marker_->set(false); }
  nlohmann::json child_report() const override { return marker_->description(); }
  void end_run(nlohmann::json& summary, nlohmann::json& manifest) override;

 private:
  std::string line_;
  std::function<std::unique_ptr<power::FrameMarker>(const power::GpioLine&)> marker_factory_;
  std::unique_ptr<power::FrameMarker> marker_;
};

MeasurementProvider gpio_marker_provider();

}  // namespace slamperf::run
