// Commands on the board over ssh, with ssh's failures turned into one clear line
// (unreachable, key rejected, unknown host key) and a non-zero exit.
#pragma once
#include <string>

#include "deploy/process.h"
#include "deploy/remote_target.h"

namespace slamperf::deploy {

// Runs a remote shell command (already quoted with shell_quote); throws UserError when ssh
// itself fails (exit 255). The command's own exit status is returned in the result.
ProcessResult run_remote(const RemoteTarget& target, const std::string& command, bool pass_stdout = false);

// Throws UserError with the fix when `program` is not on the board's PATH.
void require_remote_program(const RemoteTarget& target, const std::string& program, const std::string& why);

// Runs rsync with the target's ssh options; rsync's own failures become one line.
void run_rsync(const RemoteTarget& target, const std::vector<std::string>& args, const std::string& what);

// One line for an ssh failure (exit 255), from its stderr.
std::string describe_ssh_failure(const RemoteTarget& target, const std::string& ssh_stderr);

}  // namespace slamperf::deploy
