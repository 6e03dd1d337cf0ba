// The options of `slamperf run`, declared once: `run` parses them, and `remote` checks the
// `run` it forwards to a board against the same declarations, so both accept and refuse the
// same words in the same wording.
#pragma once
#include <boost/program_options.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace slamperf::run {

struct RunOptions {
  std::string input, output;
  std::vector<std::string> algorithms, params, sensors;
  int64_t frames = 0, start = 0;
  double frame_timeout_s = 60;
  bool realtime = false, preload = false, log_frames = false, progress = false, overwrite = false;
};

// The synopsis after "slamperf run ".
inline constexpr const char* kRunUsage = "-i <file|dir> -a <algo>[=alias] [-a ...] [-p <alias>.<param>=<value> ...] [options]";

// Adds run's own options and, one titled group each, those of every measurement provider.
void declare_run_options(boost::program_options::options_description& options, RunOptions& values);

// The checks Boost cannot do (required input and algorithm, ranges); throws UsageError.
void check_run_options(const RunOptions& values, const boost::program_options::variables_map& vm);

}  // namespace slamperf::run
