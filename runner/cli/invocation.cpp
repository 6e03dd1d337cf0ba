#include "runner/cli/invocation.h"

#include <cstdio>
#include <sstream>

#include "runner/cli/option_errors.h"
#include "runner/common/error.h"

namespace slamperf::cli {
namespace po = boost::program_options;
namespace {

// Collects bare words a command does not take, to name the first one in the error.
constexpr const char* kStray = "unexpected-argument";

std::string list_names(const std::vector<std::pair<std::string, std::string>>& items) {
  std::string names;
  for (const auto& [name, summary] : items) names += (names.empty() ? "" : ", ") + name;
  return names;
}

}  // namespace

po::parsed_options parse_words(const std::string& path, const Args& words, const po::options_description& options,
                               const po::positional_options_description& positional, po::variables_map& vm,
                               const std::vector<std::string>& positional_names) {
  try {
    auto parsed = po::command_line_parser(words).options(options).positional(positional).run();
    po::store(parsed, vm);
    return parsed;
  } catch (const po::error& e) {
    throw UsageError(option_error_message(e, positional_names) + help_hint(path));
  }
}

void notify_words(const std::string& path, po::variables_map& vm, const std::vector<std::string>& positional_names) {
  try {
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(option_error_message(e, positional_names) + help_hint(path));
  }
}

Invocation::Invocation(std::string path, Args args) : path_(std::move(path)), args_(std::move(args)) {
  options_.add_options()("help,h", "show this help");
  hidden_.add_options()(kStray, po::value<std::vector<std::string>>(), "");
}

void Invocation::positional(const char* name, const po::value_semantic* value, const char* help, int max) {
  hidden_.add_options()(name, value, help);
  positional_.add(name, max);
  positional_help_.emplace_back(name, help);
  if (max < 0) takes_all_the_rest_ = true;
}

void Invocation::subcommands(std::string noun, std::vector<std::pair<std::string, std::string>> names_and_summaries) {
  subcommand_noun_ = std::move(noun);
  subcommands_ = std::move(names_and_summaries);
}

bool Invocation::parse() {
  po::options_description all;
  all.add(options_).add(hidden_);
  po::positional_options_description positional = positional_;
  if (!takes_all_the_rest_) positional.add(kStray, -1);
  std::vector<std::string> names;
  for (const auto& [name, help] : positional_help_) names.push_back(name);
  const Args words(args_.empty() ? args_.begin() : args_.begin() + 1, args_.end());
  parsed_ = parse_words(path_, words, all, positional, vm_, names).options;
  if (vm_.count("help")) {
    std::fputs(help().c_str(), stdout);
    return false;
  }
  if (vm_.count(kStray))
    throw UsageError("unexpected argument '" + vm_[kStray].as<std::vector<std::string>>().front() + "'" +
                     help_hint(path_));
  notify_words(path_, vm_, names);
  return true;
}

std::string Invocation::help() const {
  std::ostringstream text;
  text << "usage: slamperf " << path_ << (usage_.empty() ? "" : " ") << usage_ << "\n";
  if (!about_.empty()) text << "\n" << about_ << (about_.back() == '\n' ? "" : "\n");
  if (!subcommands_.empty()) {
    text << "\n" << subcommand_noun_ << "s:\n";
    for (const auto& [name, summary] : subcommands_) {
      char line[256];
      std::snprintf(line, sizeof line, "  %-14s %s\n", name.c_str(), summary.c_str());
      text << line;
    }
    text << "(slamperf " << path_ << " <" << subcommand_noun_ << "> --help for its options)\n";
  }
  if (!positional_help_.empty()) {
    text << "\narguments:\n";
    for (const auto& [name, help] : positional_help_) {
      char line[256];
      std::snprintf(line, sizeof line, "  %-20s %s\n", ("<" + name + ">").c_str(), help.c_str());
      text << line;
    }
  }
  text << "\n" << options_;
  std::string help = text.str();
  if (help.back() != '\n') help += '\n';
  return help;
}

void Invocation::missing_subcommand() const {
  throw UsageError("missing " + subcommand_noun_ + " (" + list_names(subcommands_) + ")" + help_hint(path_));
}

}  // namespace slamperf::cli
