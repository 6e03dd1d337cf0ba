// One command line handed to one command (or sub-command). The command declares on it what it
// accepts — a synopsis, options, bare arguments — and calls parse(); parsing, --help/-h and
// the wording of every usage error are done here, the same for all commands (docs/cli.md).
//
//   int run_info(cli::Invocation& cmd) {
//     bool json = false;
//     cmd.usage("<file> [--json]");
//     cmd.add_options()("json", po::bool_switch(&json), "print JSON");
//     cmd.positional("file", po::value<std::string>()->required(), "container file");
//     if (!cmd.parse()) return 0;  // --help was printed
//     const auto file = cmd.vm()["file"].as<std::string>();
//     ...
#pragma once
#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace slamperf::cli {

// Words after the program name, from the command's own word on ("run", "-i", "x.spseq", ...).
using Args = std::vector<std::string>;

class Invocation {
 public:
  // `path`: the command as the user names it ("run", "boards detect"); `args`: its words, the
  // first being its own name (not parsed).
  Invocation(std::string path, Args args);

  // What follows "usage: slamperf PATH " in the help, e.g. "--ref <file> --est <file> [options]".
  void usage(std::string synopsis) { usage_ = std::move(synopsis); }
  // A paragraph under the usage line.
  void about(std::string text) { about_ = std::move(text); }
  // The command's options (--help/-h is already there); add titled groups with options().add().
  boost::program_options::options_description& options() { return options_; }
  boost::program_options::options_description_easy_init add_options() { return options_.add_options(); }
  // A bare argument stored as the (hidden) option `name`: `max` words, -1 for all the rest.
  // Give the value ->required() when it must be there ("missing argument <name>").
  void positional(const char* name, const boost::program_options::value_semantic* value, const char* help,
                  int max = 1);
  // The sub-commands listed in the help (set by the registry for commands that have them).
  void subcommands(std::string noun, std::vector<std::pair<std::string, std::string>> names_and_summaries);

  // Parses the words after the command's name into vm() and notifies the bound variables.
  // Returns false when --help/-h was given (the help is printed to stdout: return 0). Throws
  // UsageError (exit 2) in the one wording on any bad option or argument.
  bool parse();

  const boost::program_options::variables_map& vm() const { return vm_; }
  const Args& args() const { return args_; }
  // The options as parse() read them, in order (key, value, the words as typed).
  const std::vector<boost::program_options::option>& parsed_options() const { return parsed_; }
  const std::string& path() const { return path_; }
  // The help text --help prints.
  std::string help() const;
  // UsageError naming the missing sub-command, with the ones there are.
  [[noreturn]] void missing_subcommand() const;

 private:
  std::string path_;
  Args args_;
  std::string usage_ = "[options]", about_;
  boost::program_options::options_description options_{"options"};
  boost::program_options::options_description hidden_;
  boost::program_options::positional_options_description positional_;
  std::vector<std::pair<std::string, std::string>> positional_help_;
  bool takes_all_the_rest_ = false;
  std::string subcommand_noun_;
  std::vector<std::pair<std::string, std::string>> subcommands_;
  boost::program_options::variables_map vm_;
  std::vector<boost::program_options::option> parsed_;
};

// Parses `words` (no program name) against `options` and `positional` into `vm`, without
// notify(); Boost's errors become UsageError in the one wording, with the help hint for `path`.
// Invocation::parse() uses it; so can a command that checks another command's words (remote
// checks the `run` it forwards).
boost::program_options::parsed_options parse_words(const std::string& path, const Args& words,
                                                    const boost::program_options::options_description& options,
                                                    const boost::program_options::positional_options_description& positional,
                                                    boost::program_options::variables_map& vm,
                                                    const std::vector<std::string>& positional_names = {});

// notify() with the same error translation (required options, validators).
void notify_words(const std::string& path, boost::program_options::variables_map& vm,
                  const std::vector<std::string>& positional_names = {});

}  // namespace slamperf::cli
