#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/common/runtime_module.h"
#include "runner/explore/optimizer.h"
#include "runner/run/parent_death.h"

namespace slamperf::explore {
namespace {

// python3 explore_tpe.py with a pipe each way, one JSON object per line.
class TpeProcess {
 public:
  TpeProcess() {
    const auto script =
        std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path() / runtime_module_dir() / "explore_tpe.py";
    if (access(script.c_str(), R_OK) != 0)
      throw UserError("--optimizer tpe: '" + printable(script.string()) + "' is missing");
    const char* env = std::getenv("SLAMPERF_PYTHON");
    const std::string python = env && *env ? env : SLAMPERF_EXPLORE_PYTHON;
    int to_child[2], from_child[2];
    if (pipe2(to_child, O_CLOEXEC) != 0 || pipe2(from_child, O_CLOEXEC) != 0)
      throw UserError(std::string("--optimizer tpe: pipe: ") + std::strerror(errno));
    const pid_t parent = getpid();
    pid_ = fork();
    if (pid_ < 0) throw UserError(std::string("--optimizer tpe: fork: ") + std::strerror(errno));
    if (pid_ == 0) {
      run::end_with_parent(parent);
      setpgid(0, 0);
      dup2(to_child[0], STDIN_FILENO);
      dup2(from_child[1], STDOUT_FILENO);
      execl(python.c_str(), python.c_str(), script.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(to_child[0]);
    close(from_child[1]);
    out_ = to_child[1];
    in_ = from_child[0];
  }
  ~TpeProcess() {
    close(out_);
    close(in_);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  TpeProcess(const TpeProcess&) = delete;
  TpeProcess& operator=(const TpeProcess&) = delete;

  nlohmann::json call(const nlohmann::json& message) {
    const std::string line = message.dump() + "\n";
    for (size_t done = 0; done < line.size();) {
      const ssize_t n = write(out_, line.data() + done, line.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail();
      done += static_cast<size_t>(n);
    }
    std::string reply;
    for (;;) {
      const size_t end = buffer_.find('\n');
      if (end != std::string::npos) {
        reply = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        break;
      }
      char chunk[4096];
      const ssize_t n = read(in_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail();
      buffer_.append(chunk, static_cast<size_t>(n));
    }
    auto j = nlohmann::json::parse(reply, nullptr, false);
    if (j.is_discarded() || j.contains("error")) throw UserError("--optimizer tpe: Optuna answered '" + printable(reply) + "'");
    return j;
  }

 private:
  [[noreturn]] void fail() {
    throw UserError("--optimizer tpe: the Optuna helper stopped (python3 with python3-optuna needed; see its error above)");
  }
  pid_t pid_ = -1;
  int out_ = -1, in_ = -1;
  std::string buffer_;
};

nlohmann::json told(const Fitness& f) {
  for (double v : f)
    if (v >= kInfeasiblePenalty) return nullptr;
  return f;
}

}  // namespace

void run_tpe(const OptimizerSetup& setup, const EvaluateBatch& evaluate) {
  // A closed pipe must be an error from write(), not a signal that ends explore.
  std::signal(SIGPIPE, SIG_IGN);
  TpeProcess tpe;
  nlohmann::json dims = nlohmann::json::array();
  for (const auto& d : setup.dimensions) dims.push_back({d.lower, d.upper, d.integer});
  nlohmann::json f0 = setup.f0;
  for (auto& v : f0) v = std::min(v.get<double>(), kInfeasiblePenalty);
  tpe.call({{"cmd", "init"}, {"dims", dims}, {"nobj", setup.f0.size()}, {"seed", setup.seed}, {"x0", setup.x0}, {"f0", f0}});
  for (;;) {
    std::vector<std::vector<double>> xs;
    std::vector<int64_t> numbers;
    for (size_t i = 0; i < setup.batch; ++i) {
      auto reply = tpe.call({{"cmd", "ask"}});
      numbers.push_back(reply.at("number").get<int64_t>());
      xs.push_back(reply.at("x").get<std::vector<double>>());
    }
    std::vector<Fitness> fs;
    const bool more = evaluate(xs, fs);
    for (size_t i = 0; i < fs.size(); ++i) tpe.call({{"cmd", "tell"}, {"number", numbers[i]}, {"values", told(fs[i])}});
    if (!more) return;
  }
}

}  // namespace slamperf::explore
