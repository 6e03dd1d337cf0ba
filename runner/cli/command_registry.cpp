#include "cli/command_registry.h"

#include <algorithm>
#include <cstring>
#include <iostream>

namespace slamperf::cli {
namespace {
std::vector<Command>& registry() {
  static std::vector<Command> list;  // function-local: safe during static initialisation
  return list;
}
}  // namespace

void register_command(const Command& command) {
  auto& list = registry();
  list.push_back(command);
  std::sort(list.begin(), list.end(),
            [](const Command& a, const Command& b) { return std::strcmp(a.name, b.name) < 0; });
}

const std::vector<Command>& commands() { return registry(); }

const Command* find_command(const std::string& name) {
  for (const auto& c : registry())
    if (name == c.name) return &c;
  return nullptr;
}

std::vector<const char*> to_argv(const Args& args) {
  std::vector<const char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  return argv;
}

bool parse_options(const Args& args, const boost::program_options::options_description& options,
                   const boost::program_options::positional_options_description& positional,
                   boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  auto argv = to_argv(args);
  po::store(po::command_line_parser(static_cast<int>(args.size()), argv.data())
                .options(options)
                .positional(positional)
                .run(),
            vm);
  if (vm.count("help")) {
    std::cout << options << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace slamperf::cli
