#include "tests/deploy/sshd_fixture.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

namespace fs = std::filesystem;

namespace slamperf::test {

int unused_local_port() {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  close(fd);
  return ntohs(addr.sin_port);
}

namespace {
std::string user_name() {
  const char* u = std::getenv("USER");
  if (u && *u) return u;
  auto r = run_command("id -un");
  return r.out.substr(0, r.out.find('\n'));
}
bool port_open(int port) {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  bool ok = connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  close(fd);
  return ok;
}
}  // namespace

SshdFixture::SshdFixture(const std::string& board_path, const std::vector<std::string>& board_env) {
  const fs::path sshd = "/usr/sbin/sshd";
  if (!fs::exists(sshd) || run_command("command -v ssh-keygen && command -v ssh && command -v rsync").exit_code != 0) {
    why_ = "sshd, ssh-keygen, ssh or rsync not installed (openssh-server, openssh-client, rsync)";
    return;
  }
  const fs::path d = tmp_.path();
  fs::permissions(d, fs::perms::owner_all);  // sshd's StrictModes-like checks on key files
  user_key_ = d / "user_key";
  wrong_key_ = d / "wrong_key";
  auto keygen = run_command("ssh-keygen -q -t ed25519 -N '' -f '" + (d / "host_key").string() + "' && ssh-keygen -q -t ed25519 -N '' -f '" +
                            user_key_.string() + "' && ssh-keygen -q -t ed25519 -N '' -f '" + wrong_key_.string() + "'");
  if (keygen.exit_code != 0) {
    why_ = "ssh-keygen failed: " + keygen.err;
    return;
  }
  fs::copy_file(d / "user_key.pub", d / "authorized_keys");
  port_ = unused_local_port();
  {
    std::ofstream cfg(d / "sshd_config");
    cfg << "Port " << port_ << "\nListenAddress 127.0.0.1\nHostKey " << (d / "host_key").string()
        << "\nAuthorizedKeysFile " << (d / "authorized_keys").string()
        << "\nPidFile " << (d / "sshd.pid").string()
        << "\nPasswordAuthentication no\nKbdInteractiveAuthentication no\nUsePAM no\nStrictModes no\n"
           "PermitRootLogin prohibit-password\nSubsystem sftp internal-sftp\nLogLevel ERROR\n";
    // The board's sessions get a home of their own: this machine's root ~/.bashrc (which bash
    // reads for ssh commands) may be slow (pyenv init: 0.7 s a command) or print things.
    fs::create_directories(d / "home");
    std::string env = " HOME=" + (d / "home").string();
    if (!board_path.empty()) env += " PATH=" + board_path;
    for (const auto& e : board_env) env += " \"" + e + "\"";
    cfg << "SetEnv" << env << "\n";
  }
  {
    std::ofstream kh(d / "known_hosts");
    std::ifstream pub(d / "host_key.pub");
    std::string key;
    std::getline(pub, key);
    kh << "[127.0.0.1]:" << port_ << " " << key << "\n";
  }
  ssh_config_ = d / "ssh_config";
  {
    std::ofstream sc(ssh_config_);
    sc << "Host *\n  UserKnownHostsFile " << (d / "known_hosts").string()
       << "\n  StrictHostKeyChecking yes\n  GlobalKnownHostsFile /dev/null\n  LogLevel ERROR\n";
  }
  std::error_code ec;
  fs::create_directories("/run/sshd", ec);  // sshd's privilege separation directory
  pid_t pid = fork();
  if (pid == 0) {
    // A test that crashes must not leave sshd holding ctest's output pipe open.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    execl(sshd.c_str(), sshd.c_str(), "-D", "-e", "-f", (d / "sshd_config").c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  pid_ = pid;
  for (int i = 0; i < 100 && !port_open(port_); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!port_open(port_)) {
    why_ = "sshd did not start on port " + std::to_string(port_);
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  setenv("SLAMPERF_SSH_CONFIG", ssh_config_.c_str(), 1);
}

SshdFixture::~SshdFixture() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  unsetenv("SLAMPERF_SSH_CONFIG");
}

std::string SshdFixture::host() const { return user_name() + "@127.0.0.1:" + std::to_string(port_); }

}  // namespace slamperf::test
