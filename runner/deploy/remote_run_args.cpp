#include "runner/deploy/remote_run_args.h"

#include "runner/common/error.h"

namespace slamperf::deploy {
namespace {

// Whether `arg` is the option with short form `s` or long form `l`. A value given in the same
// word (after "=" of the long form, or glued to the short one: -iX) goes to `inline_value`,
// which stays empty when the value is the next word.
bool match(const std::string& arg, const char* s, const char* l, std::optional<std::string>& inline_value) {
  const std::string shrt = s, lng = l;
  inline_value.reset();
  if (arg == shrt || arg == lng) return true;
  if (arg.rfind(lng + "=", 0) == 0) {
    inline_value = arg.substr(lng.size() + 1);
    return true;
  }
  if (arg.size() > 2 && arg.rfind(shrt, 0) == 0 && arg[1] != '-') {
    inline_value = arg.substr(2);
    return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> canonical_run_words(const std::vector<boost::program_options::option>& parsed) {
  std::vector<std::string> words = {"run"};
  for (const auto& o : parsed) {
    if (o.string_key == "input" || o.string_key == "output") {
      for (const auto& value : o.value) words.insert(words.end(), {"--" + o.string_key, value});
    } else if (o.string_key == "overwrite") {
      words.push_back("--overwrite");
    } else {
      words.insert(words.end(), o.original_tokens.begin(), o.original_tokens.end());
    }
  }
  return words;
}

RunArgs split_run_args(const std::vector<std::string>& args) {
  RunArgs r;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") {  // "--" and the rest are positional: forwarded unchanged
      r.args.insert(r.args.end(), args.begin() + static_cast<std::ptrdiff_t>(i), args.end());
      break;
    }
    if (a == "--overwrite") {  // the board's folder is always a fresh one
      r.overwrite = true;
      continue;
    }
    std::optional<std::string> value;
    const bool is_input = match(a, "-i", "--input", value);
    const bool is_output = !is_input && match(a, "-o", "--output", value);
    if (!is_input && !is_output) {
      r.args.push_back(a);
      continue;
    }
    if (!value) {
      if (i + 1 >= args.size()) throw UsageError("option '" + a + "' of the remote run needs a value");
      value = args[++i];
    }
    if (is_output) {
      r.output = *value;
    } else {
      r.args.push_back("-i");
      r.input_slots.push_back(r.args.size());
      r.args.push_back(*value);
    }
  }
  return r;
}

}  // namespace slamperf::deploy
