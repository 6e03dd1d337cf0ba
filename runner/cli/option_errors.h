// The one wording of command-line usage errors, for every command (docs/cli.md):
//   unknown option '--foo'
//   missing argument for '--output'        (an option given without its value)
//   missing required option '--est'
//   missing argument <file>                (a bare argument the command needs)
//   unexpected argument 'x'
//   option '--frames' given more than once
// Each is printed as one line, "slamperf CMD: error: MESSAGE (see slamperf PATH --help)",
// and exits 2.
#pragma once
#include <boost/program_options/errors.hpp>

#include <string>
#include <vector>

namespace slamperf::cli {

// `positional_names`: the hidden options that collect bare arguments, so that a missing one
// is named as an argument (<file>) and not as an option nobody can type (--file).
std::string option_error_message(const boost::program_options::error& e,
                                 const std::vector<std::string>& positional_names = {});

// " (see slamperf PATH --help)"
std::string help_hint(const std::string& path);

}  // namespace slamperf::cli
