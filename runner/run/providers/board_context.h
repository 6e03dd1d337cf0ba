// What the measurement providers share about the board: its profile, sysfs root and rails,
// detected once for the whole run (--board, --sysfs-root), and the CPUs left to the runner's
// own threads once the pinning provider has chosen the algorithms' CPUs.
#pragma once

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "boards/detect/board_detect.h"

namespace slamperf::run {

class BoardContext {
 public:
  BoardContext(std::string board, std::filesystem::path sysfs_root, bool given);

  static void add_options(boost::program_options::options_description& options);
  static std::shared_ptr<BoardContext> from_options(const boost::program_options::variables_map& vm);

  // --board or --sysfs-root was on the command line.
  bool given() const { return given_; }
  const std::filesystem::path& sysfs_root() const { return sysfs_root_; }

  // Asked before resolve(): hold the rails' sensor files open for sampling.
  void want_power_rails() { open_readers_ = true; }
  // Detects the board on the first call, returns that detection after. Throws UserError for
  // an unknown board name.
  boards::Detection& resolve();
  bool resolved() const { return detection_.has_value(); }

  // CPUs for the runner's own threads (the power sampler): those outside the measured set,
  // empty when any CPU will do.
  void set_runner_cpus(std::vector<int> cpus) { runner_cpus_ = std::move(cpus); }
  const std::vector<int>& runner_cpus() const { return runner_cpus_; }

  // manifest.json "measurements.board": profile, detection, CPU states and temperatures at
  // start (when resolved) and now. Nothing when it was never resolved.
  void record(nlohmann::json& manifest) const;

 private:
  std::string board_;
  std::filesystem::path sysfs_root_;
  bool given_ = false, open_readers_ = false;
  std::optional<boards::Detection> detection_;
  nlohmann::json cpus_at_start_, temperatures_at_start_;
  std::vector<int> runner_cpus_;
};

}  // namespace slamperf::run
