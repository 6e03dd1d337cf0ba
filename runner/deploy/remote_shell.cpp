#include "runner/deploy/remote_shell.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "runner/common/error.h"

namespace slamperf::deploy {

namespace {
bool contains(const std::string& s, const char* what) { return s.find(what) != std::string::npos; }
}  // namespace

std::string describe_ssh_failure(const RemoteTarget& target, const std::string& err) {
  const std::string board = target.display();
  const std::string reason = last_line(err);
  if (contains(err, "Host key verification failed") || contains(err, "No ED25519 host key") ||
      contains(err, "host key for") || contains(err, "REMOTE HOST IDENTIFICATION HAS CHANGED"))
    return "host key of " + board + " is unknown or changed (" + reason +
           "); check it and add it to known_hosts by running `ssh` once by hand";
  if (contains(err, "Permission denied"))
    return "cannot log in to " + board + ": key rejected (" + reason + "); check --identity and the board's authorized_keys";
  if (contains(err, "Connection refused") || contains(err, "timed out") || contains(err, "No route") ||
      contains(err, "Could not resolve") || contains(err, "Network is unreachable"))
    return "cannot reach " + board + " (" + reason + ")";
  return "ssh to " + board + " failed (" + (reason.empty() ? std::string("exit 255") : reason) + ")";
}

ProcessResult run_remote(const RemoteTarget& target, const std::string& command, bool pass_stdout) {
  ProcessResult r = run_process(ssh_argv(target, command), pass_stdout);
  if (r.exit_code == 127 && contains(r.err, "ssh: "))
    throw UserError("ssh not found on this machine (install openssh-client)");
  if (r.exit_code == 255) throw UserError(describe_ssh_failure(target, r.err));
  return r;
}

void require_remote_program(const RemoteTarget& target, const std::string& program, const std::string& why) {
  auto r = run_remote(target, "command -v " + shell_quote(program) + " >/dev/null");
  if (r.exit_code != 0)
    throw UserError(program + " is not installed on the board " + target.display() + " (needed " + why +
                    "; install it there, e.g. `sudo apt install " + program + "`)");
}

std::string run_rsync(const RemoteTarget& target, const std::vector<std::string>& args, const std::string& what) {
  std::vector<std::string> argv{"rsync", "-e", rsync_shell(target)};
  argv.insert(argv.end(), args.begin(), args.end());
  ProcessResult r = run_process(argv);
  if (r.exit_code == 0) return r.out;
  if (r.exit_code == 127 && contains(r.err, "rsync: "))
    throw UserError("rsync not found on this machine (install rsync)");
  if (contains(r.err, "rsync: not found") || contains(r.err, "rsync: command not found"))
    throw UserError("rsync is not installed on the board " + target.display() + " (install it there)");
  if (r.exit_code == 255 || (contains(r.err, "connection unexpectedly closed") && contains(r.err, "ssh")))
    throw UserError(describe_ssh_failure(target, r.err));
  if (contains(r.err, "No space left on device"))
    throw UserError(what + ": the disk is full (" + last_line(r.err) + ")");
  throw UserError(what + " failed (rsync exit " + std::to_string(r.exit_code) + ": " + last_line(r.err) + ")");
}

SharedConnection::SharedConnection(RemoteTarget& target) : target_(target) {
  if (const char* off = std::getenv("SLAMPERF_SSH_SHARE"); off && std::string(off) == "0") return;
  const char* runtime = std::getenv("XDG_RUNTIME_DIR");
  std::string tmpl = std::string(runtime && *runtime ? runtime : "/tmp") + "/slamperf-ssh-XXXXXX";
  if (!mkdtemp(tmpl.data())) return;  // no sharing: every call connects on its own
  dir_ = tmpl;
  target_.control_path = dir_ + "/%C";  // a socket path must stay under ~100 characters
}

SharedConnection::~SharedConnection() {
  if (dir_.empty()) return;
  // `ssh -O exit` with the same options (the socket name %C hashes user, host and port).
  std::vector<std::string> argv = ssh_argv(target_, "");
  argv.pop_back();
  argv.insert(argv.end() - 2, {"-O", "exit"});
  run_process(argv);
  target_.control_path.clear();
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

}  // namespace slamperf::deploy
