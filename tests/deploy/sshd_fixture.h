// A throwaway sshd on 127.0.0.1 that plays the board: its own host key, user key, port and
// config in a temp dir, running as the current user. SSH_CONFIG is written so that ssh checks
// the host key against the fixture's own known_hosts (SLAMPERF_SSH_CONFIG points at it).
#pragma once
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/test_support.h"

namespace slamperf::test {

class SshdFixture {
 public:
  // board_path: the PATH of sessions on the board (a board without rsync: a PATH without it).
  // board_env: more NAME=VALUE of the board's sessions (e.g. SLAMPERF_BOARD_EMULATOR=qemu-arm-static
  // for a board that executes programs as another architecture).
  explicit SshdFixture(const std::string& board_path = "", const std::vector<std::string>& board_env = {});
  ~SshdFixture();
  SshdFixture(const SshdFixture&) = delete;
  SshdFixture& operator=(const SshdFixture&) = delete;

  bool available() const { return pid_ > 0; }
  const std::string& why_unavailable() const { return why_; }
  int port() const { return port_; }
  std::string host() const;                       // user@127.0.0.1:port
  const std::filesystem::path& identity() const { return user_key_; }
  const std::filesystem::path& wrong_identity() const { return wrong_key_; }
  const std::filesystem::path& ssh_config() const { return ssh_config_; }
  const std::filesystem::path& dir() const { return tmp_.path(); }

 private:
  TempDir tmp_;
  std::filesystem::path user_key_, wrong_key_, ssh_config_;
  int port_ = 0;
  pid_t pid_ = -1;
  std::string why_;
};

// A TCP port on 127.0.0.1 that nothing listens on (bound, then released).
int unused_local_port();

}  // namespace slamperf::test
