#include "cli/command_registry.h"

#include <algorithm>
#include <cstring>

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

}  // namespace slamperf::cli
