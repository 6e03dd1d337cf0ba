#include "runner/cli/option_errors.h"

#include <algorithm>

namespace slamperf::cli {
namespace po = boost::program_options;

std::string option_error_message(const po::error& e, const std::vector<std::string>& positional_names) {
  if (const auto* u = dynamic_cast<const po::unknown_option*>(&e)) {
    std::string name = u->get_option_name();
    name = name.substr(0, name.find('='));  // --foo=3 names the option --foo
    return "unknown option '" + name + "'";
  }
  if (const auto* s = dynamic_cast<const po::invalid_command_line_syntax*>(&e);
      s && s->kind() == po::invalid_syntax::missing_parameter)
    return "missing argument for '" + s->get_option_name() + "'";
  if (const auto* r = dynamic_cast<const po::required_option*>(&e)) {
    const std::string name = r->get_option_name();  // "--file"
    const std::string bare = name.rfind("--", 0) == 0 ? name.substr(2) : name;
    if (std::find(positional_names.begin(), positional_names.end(), bare) != positional_names.end())
      return "missing argument <" + bare + ">";
    return "missing required option '" + name + "'";
  }
  if (const auto* m = dynamic_cast<const po::multiple_occurrences*>(&e))
    return "option '" + m->get_option_name() + "' given more than once";
  return e.what();  // invalid values, ambiguous abbreviations: Boost names the option and the value
}

std::string help_hint(const std::string& path) { return " (see slamperf " + path + " --help)"; }

}  // namespace slamperf::cli
