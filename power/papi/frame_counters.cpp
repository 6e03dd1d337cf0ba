#include "power/papi/frame_counters.h"

#include "power/sysfs/sysfs_file.h"

namespace slamperf::power {

FrameCounters::FrameCounters(std::unique_ptr<PapiApi> api, std::vector<std::string> events,
                             std::string paranoid_path)
    : api_(std::move(api)), events_(std::move(events)), paranoid_path_(std::move(paranoid_path)) {
  slot_.assign(events_.size(), -1);
}

bool FrameCounters::setup() {
  auto level = read_attribute(paranoid_path_);
  paranoid_ = level ? *level : "";
  auto why = [&](int rc) { return api_->strerror(rc) + " (" + std::to_string(rc) + ")"; };
  auto context = [&] {
    std::string c;
    const std::string reason = api_ ? api_->disabled_reason() : "";
    if (!reason.empty()) c += "; perf_event component disabled: " + reason;
    if (!paranoid_.empty()) c += "; perf_event_paranoid=" + paranoid_;
    else c += "; no /proc/sys/kernel/perf_event_paranoid (kernel without perf events)";
    return c;
  };
  if (!api_) {
    warnings_.push_back("PAPI counters unavailable: slamperf was built without PAPI (libpapi-dev)");
    return false;
  }
  const int rc = api_->library_init();
  if (rc != api_->version_current()) {
    warnings_.push_back("PAPI counters unavailable: PAPI_library_init returned " + std::to_string(rc) +
                        (rc > 0 ? " (header/library version mismatch)" : " " + why(rc)));
    return false;
  }
  if (int c = api_->create_eventset(&eventset_); c != 0) {
    warnings_.push_back("PAPI counters unavailable: PAPI_create_eventset: " + why(c));
    return false;
  }
  if (int c = api_->set_inherit(eventset_); c != 0)
    warnings_.push_back("PAPI: cannot count threads created later (PAPI_INHERIT: " + why(c) +
                        "); counting the frame-loop thread only");
  int added = 0;
  for (size_t i = 0; i < events_.size(); ++i) {
    int c = api_->add_named_event(eventset_, events_[i]);
    if (c != 0) {
      warnings_.push_back("PAPI event " + events_[i] + " unavailable: " + why(c) + context());
      continue;
    }
    slot_[i] = added++;
  }
  readings_.assign(static_cast<size_t>(added > 0 ? added : 1), 0);
  if (int c = api_->start(eventset_); c != 0) {
    warnings_.push_back("PAPI counters unavailable: PAPI_start: " + why(c) +
                        (added == 0 ? " (no event could be added)" : "") + context());
    return false;
  }
  counting_ = added > 0;
  return counting_;
}

void FrameCounters::frame_begin() {
  if (counting_) api_->reset(eventset_);
}

void FrameCounters::frame_end(std::span<int64_t> values) {
  const bool ok = counting_ && api_->read(eventset_, readings_.data()) == 0;
  for (size_t i = 0; i < events_.size() && i < values.size(); ++i)
    values[i] = ok && slot_[i] >= 0 ? static_cast<int64_t>(readings_[static_cast<size_t>(slot_[i])]) : -1;
}

}  // namespace slamperf::power
