// Where a board is reached: `user@host[:port]`, an optional identity file, and how ssh/rsync are
// invoked for it. Everything goes through the user's own ssh (their ~/.ssh/config, agent,
// ProxyJump); BatchMode keeps ssh from asking for a password and makes an unknown host key an
// error instead of a prompt. SLAMPERF_SSH_CONFIG=FILE passes `-F FILE` (tests use it).
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace slamperf::deploy {

struct RemoteTarget {
  std::string user;                    // empty: ssh's default (config or local user)
  std::string host;                    // name, IPv4 or [IPv6]
  std::optional<int> port;             // empty: ssh's default (config or 22)
  std::string identity;                // -i KEY, empty for the agent/config default
  std::string control_path;            // ssh ControlPath of a shared connection (SharedConnection)

  std::string login() const;           // user@host (or host)
  std::string display() const;         // user@host:port, for messages
};

// Parses `user@host[:port]`; throws UsageError naming --host on anything malformed.
RemoteTarget parse_remote_target(const std::string& spec, const std::string& identity);

// `ssh <options> login -- <remote command>`: the remote command is one string that the board's
// shell parses, so every argument must go through shell_quote().
std::vector<std::string> ssh_argv(const RemoteTarget& target, const std::string& remote_command);
// The `-e` value rsync needs to reach the target with the same options.
std::string rsync_shell(const RemoteTarget& target);

// Single-quotes a word for a POSIX shell: no file name or parameter value can inject a command.
std::string shell_quote(const std::string& word);
std::string shell_join(const std::vector<std::string>& words);

}  // namespace slamperf::deploy
