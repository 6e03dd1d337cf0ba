#include "runner/cli/command_registry.h"

#include <algorithm>
#include <cstring>

#include "runner/cli/option_errors.h"
#include "runner/common/error.h"

namespace slamperf::cli {
namespace {

std::vector<Command>& registry() {
  static std::vector<Command> list;  // function-local: safe during static initialisation
  return list;
}

int require_subcommand(Invocation& command) {
  if (!command.parse()) return 0;
  command.missing_subcommand();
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

int run_command(const Command& command, const Args& args) {
  const std::string name = command.name;
  // A word that is not an option names the sub-command; options go to the command itself.
  if (!command.subcommands.empty() && args.size() >= 2 && !args[1].empty() && args[1][0] != '-') {
    std::string names;
    for (const auto& sub : command.subcommands) {
      if (args[1] == sub.name) {
        Invocation invocation(name + " " + sub.name, Args(args.begin() + 1, args.end()));
        return sub.run(invocation);
      }
      names += (names.empty() ? "" : ", ") + std::string(sub.name);
    }
    throw UsageError("unknown " + std::string(command.subcommand_noun) + " '" + args[1] + "' (" + names + ")" +
                     help_hint(name));
  }
  Invocation invocation(name, args);
  if (!command.subcommands.empty()) {
    std::vector<std::pair<std::string, std::string>> subs;
    for (const auto& sub : command.subcommands) subs.emplace_back(sub.name, sub.summary);
    invocation.subcommands(command.subcommand_noun, std::move(subs));
  }
  return (command.run ? command.run : require_subcommand)(invocation);
}

}  // namespace slamperf::cli
