// The `slamperf run` arguments that `slamperf remote` forwards to the board: the inputs (-i)
// are local files that must be replaced by their copies in the board's dataset cache, and the
// output (-o) is a local folder: the board writes to a results folder of its own instead.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace slamperf::deploy {

struct RunArgs {
  std::vector<std::string> args;       // everything else, in order ("run" first)
  std::vector<size_t> input_slots;     // indices in args whose value is a local input path
  std::optional<std::string> output;   // -o / --output, removed from args
  bool overwrite = false;              // --overwrite, removed from args: it is about the local folder
};

// Accepts -i X, -iX, --input X, --input=X and the same for -o/--output; takes --overwrite out. Throws UsageError
// naming the option when its value is missing.
RunArgs split_run_args(const std::vector<std::string>& args);

}  // namespace slamperf::deploy
