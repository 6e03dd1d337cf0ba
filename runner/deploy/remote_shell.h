// Commands on the board over ssh, with ssh's failures turned into one clear line
// (unreachable, key rejected, unknown host key) and a non-zero exit.
#pragma once
#include <string>

#include "runner/deploy/process.h"
#include "runner/deploy/remote_target.h"

namespace slamperf::deploy {

// Runs a remote shell command (already quoted with shell_quote); throws UserError when ssh
// itself fails (exit 255). The command's own exit status is returned in the result.
ProcessResult run_remote(const RemoteTarget& target, const std::string& command, bool pass_stdout = false);

// Throws UserError with the fix when `program` is not on the board's PATH.
void require_remote_program(const RemoteTarget& target, const std::string& program, const std::string& why);

// Runs rsync with the target's ssh options; rsync's own failures become one line. Returns
// what rsync printed on stdout (e.g. --itemize-changes).
std::string run_rsync(const RemoteTarget& target, const std::vector<std::string>& args, const std::string& what);

// One ssh connection for all the ssh/rsync calls of a command (deploy makes about ten): the
// first call becomes the master (ControlMaster=auto, ControlPersist=60), the others reuse it,
// which saves a key exchange and login each — seconds on a board behind Wi-Fi. The control
// socket lives in a private temporary folder; the destructor closes the master and removes it.
// SLAMPERF_SSH_SHARE=0 turns it off.
class SharedConnection {
 public:
  explicit SharedConnection(RemoteTarget& target);
  ~SharedConnection();
  SharedConnection(const SharedConnection&) = delete;
  SharedConnection& operator=(const SharedConnection&) = delete;

 private:
  RemoteTarget& target_;
  std::string dir_;
};

// One line for an ssh failure (exit 255), from its stderr.
std::string describe_ssh_failure(const RemoteTarget& target, const std::string& ssh_stderr);

}  // namespace slamperf::deploy
