// The `slamperf run` arguments that `slamperf remote` forwards to the board: the inputs (-i)
// are local files that must be replaced by their copies in the board's dataset cache, and the
// output (-o) is a local folder: the board writes to a results folder of its own instead.
#pragma once
#include <boost/program_options/option.hpp>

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

// The words of a `run` as run's own parser read them (`parsed`: its options in order), with the
// input, output and --overwrite spelled in full (--input X, --output X) whatever the user typed
// (-iX, --inp X, --out=X), every other option as typed: "run" first, for split_run_args.
std::vector<std::string> canonical_run_words(const std::vector<boost::program_options::option>& parsed);

}  // namespace slamperf::deploy
