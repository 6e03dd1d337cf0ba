#include "runner/deploy/remote_target.h"

#include <cctype>
#include <cstdlib>

#include "runner/common/error.h"

namespace slamperf::deploy {

namespace {

bool valid_name(const std::string& s) {
  if (s.empty() || s.front() == '-') return false;  // never let a value become an ssh option
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' || c == ':'))
      return false;
  return true;
}

std::vector<std::string> common_options(const RemoteTarget& t) {
  std::vector<std::string> o;
  if (const char* cfg = std::getenv("SLAMPERF_SSH_CONFIG"); cfg && *cfg) o.insert(o.end(), {"-F", cfg});
  o.insert(o.end(), {"-o", "BatchMode=yes", "-o", "ConnectTimeout=10"});
  if (t.port) o.insert(o.end(), {"-p", std::to_string(*t.port)});
  if (!t.identity.empty()) o.insert(o.end(), {"-i", t.identity, "-o", "IdentitiesOnly=yes"});
  if (!t.control_path.empty())
    o.insert(o.end(), {"-o", "ControlMaster=auto", "-o", "ControlPath=" + t.control_path, "-o", "ControlPersist=60"});
  return o;
}

}  // namespace

std::string RemoteTarget::login() const { return user.empty() ? host : user + "@" + host; }

std::string RemoteTarget::display() const {
  return login() + (port ? ":" + std::to_string(*port) : std::string());
}

RemoteTarget parse_remote_target(const std::string& spec, const std::string& identity) {
  RemoteTarget t;
  t.identity = identity;
  std::string rest = spec;
  if (auto at = rest.rfind('@'); at != std::string::npos) {
    t.user = rest.substr(0, at);
    rest = rest.substr(at + 1);
    if (!valid_name(t.user) || t.user.find(':') != std::string::npos)
      throw UsageError("--host '" + spec + "': bad user name (expected user@host[:port])");
  }
  std::string port;
  if (!rest.empty() && rest.front() == '[') {  // [IPv6]:port
    auto close = rest.find(']');
    if (close == std::string::npos) throw UsageError("--host '" + spec + "': missing ']'");
    t.host = rest.substr(1, close - 1);
    if (close + 1 < rest.size()) {
      if (rest[close + 1] != ':') throw UsageError("--host '" + spec + "': expected ':port' after ']'");
      port = rest.substr(close + 2);
    }
  } else if (auto colon = rest.find(':'); colon != std::string::npos) {
    t.host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  } else {
    t.host = rest;
  }
  if (!valid_name(t.host)) throw UsageError("--host '" + spec + "': bad host name (expected user@host[:port])");
  if (!port.empty() || (spec.back() == ':')) {
    char* end = nullptr;
    long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end || p < 1 || p > 65535)
      throw UsageError("--host '" + spec + "': port must be 1..65535");
    t.port = static_cast<int>(p);
  }
  return t;
}

std::vector<std::string> ssh_argv(const RemoteTarget& target, const std::string& remote_command) {
  std::vector<std::string> argv{"ssh"};
  auto o = common_options(target);
  argv.insert(argv.end(), o.begin(), o.end());
  argv.push_back("--");
  argv.push_back(target.login());
  argv.push_back(remote_command);
  return argv;
}

std::string rsync_shell(const RemoteTarget& target) {
  std::vector<std::string> words{"ssh"};
  auto o = common_options(target);
  words.insert(words.end(), o.begin(), o.end());
  return shell_join(words);  // rsync splits -e on blanks but honours quotes
}

std::string shell_quote(const std::string& word) {
  std::string q = "'";
  for (char c : word) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

std::string shell_join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) {
    if (!s.empty()) s += ' ';
    s += shell_quote(w);
  }
  return s;
}

}  // namespace slamperf::deploy
