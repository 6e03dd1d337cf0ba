#include "runner/sweep/job_engine.h"

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "runner/common/error.h"
#include "runner/sweep/child_process.h"

namespace fs = std::filesystem;

namespace slamperf::sweep {

EngineKind parse_engine(const std::string& name) {
  if (name == "local") return EngineKind::local;
  if (name == "parallel") return EngineKind::parallel;
  if (name == "slurm") return EngineKind::slurm;
  throw UsageError("--engine " + name + ": unknown engine (local, parallel or slurm)");
}

const char* to_string(EngineKind kind) {
  switch (kind) {
    case EngineKind::local: return "local";
    case EngineKind::parallel: return "parallel";
    case EngineKind::slurm: return "slurm";
  }
  return "?";
}

bool job_finished(const fs::path& result_dir) {
  std::ifstream in(result_dir / "summary.json");
  if (!in) return false;
  try {
    const auto summary = nlohmann::json::parse(in);
    const std::string status = summary.value("status", "");
    return status == "ok" || status == "failed";
  } catch (const std::exception&) {
    return false;  // half-written
  }
}

std::string stable_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

bool program_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && access((fs::path(dir) / name).c_str(), X_OK) == 0) return true;
  return false;
}

void check_engine(EngineKind engine, const std::vector<std::string>& boards) {
  if (engine == EngineKind::parallel && !program_on_path("parallel"))
    throw UsageError("--engine parallel: GNU parallel is not installed (apt-get install parallel)");
  if (engine == EngineKind::slurm) check_slurm(boards);
}

fs::path self_exe() { return fs::read_symlink("/proc/self/exe"); }

fs::path batch_file(const JobBatch& batch) { return batch.work_dir / (batch.name + ".json"); }

fs::path job_log(const JobBatch& batch, size_t index) {
  const fs::path& log = batch.jobs.at(index).log;
  return log.empty() ? batch.work_dir / "logs" / (std::to_string(index) + ".log") : log;
}

void write_batch(const JobBatch& batch) {
  nlohmann::json j = {{"boards", batch.boards}, {"jobs", nlohmann::json::array()}};
  for (const Job& job : batch.jobs) {
    j["jobs"].push_back({{"id", job.id}, {"board", job.board}, {"argv", job.argv}, {"result_dir", job.result_dir.string()}});
    if (!job.log.empty()) j["jobs"].back()["log"] = job.log.string();
  }
  fs::create_directories(batch.work_dir / "logs");
  const fs::path file = batch_file(batch), tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(1) << "\n";
    if (!out) throw UserError("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

JobBatch read_batch(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw UserError("cannot read " + file.string());
  JobBatch batch;
  batch.work_dir = file.parent_path();
  batch.name = file.stem().string();
  try {
    const auto j = nlohmann::json::parse(in);
    batch.boards = j.at("boards").get<std::vector<std::string>>();
    for (const auto& job : j.at("jobs"))
      batch.jobs.push_back({job.at("id").get<std::string>(), job.at("board").get<std::string>(),
                            job.at("argv").get<std::vector<std::string>>(), job.at("result_dir").get<std::string>(),
                            job.value("log", std::string())});
  } catch (const nlohmann::json::exception& e) {
    throw UserError(file.string() + " is damaged (" + e.what() + ")");
  }
  return batch;
}

namespace {

long long now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// One line with one write() on an O_APPEND file: lines of concurrent jobs never interleave.
void append_attempt(const fs::path& work_dir, const std::string& line) {
  const fs::path file = work_dir / "attempts.tsv";
  const int fd = open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw UserError("cannot write " + file.string() + ": " + std::strerror(errno));
  const std::string text = line + "\n";
  const bool ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  close(fd);
  if (!ok) throw UserError("cannot write " + file.string());
}

}  // namespace

int exec_job(const fs::path& batch_path, size_t index) {
  const JobBatch batch = read_batch(batch_path);
  if (index >= batch.jobs.size())
    throw UsageError("--job " + std::to_string(index) + ": " + batch_path.string() + " has " +
                     std::to_string(batch.jobs.size()) + " jobs");
  const Job& job = batch.jobs[index];
  if (job_finished(job.result_dir)) return 0;
  std::error_code ec;
  fs::remove_all(job.result_dir, ec);  // a half-written result: redone from scratch
  if (ec) throw UserError("cannot remove the unfinished result " + job.result_dir.string() + ": " + ec.message());
  fs::create_directories(job.result_dir.parent_path());
  const std::string key = std::to_string(index) + "\t" + job.board + "\t";
  append_attempt(batch.work_dir, "begin\t" + key + std::to_string(now_ns()));
  std::vector<std::string> argv{self_exe().string()};
  argv.insert(argv.end(), job.argv.begin(), job.argv.end());
  const fs::path log = job_log(batch, index);
  fs::create_directories(log.parent_path());
  const int code = run_child(argv, log);
  append_attempt(batch.work_dir, "end\t" + key + std::to_string(now_ns()) + "\t" + std::to_string(code));
  const bool finished = job_finished(job.result_dir);
  std::fprintf(stderr, "slamperf sweep: %s on %s: %s\n", job.id.c_str(), job.board.c_str(),
               finished ? "done" : ("unfinished (exit " + std::to_string(code) + ", log " +
                                    log.string() + ")").c_str());
  if (finished) return 0;
  return code == 0 ? 1 : code;
}

std::vector<Attempt> read_attempts(const fs::path& work_dir) {
  std::vector<Attempt> attempts;
  std::ifstream in(work_dir / "attempts.tsv");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string kind, board;
    size_t index = 0;
    long long ns = 0;
    int code = -1;
    if (!(fields >> kind >> index >> board >> ns)) continue;
    if (kind == "begin") {
      attempts.push_back({index, board, ns, 0, -1});
    } else if (kind == "end" && (fields >> code)) {
      // the latest begin of this job without an end
      for (auto it = attempts.rbegin(); it != attempts.rend(); ++it)
        if (it->index == index && it->end_ns == 0) {
          it->end_ns = ns;
          it->exit_code = code;
          break;
        }
    }
  }
  return attempts;
}

int run_batch(EngineKind engine, const JobBatch& batch) {
  write_batch(batch);
  std::vector<size_t> pending;
  for (size_t i = 0; i < batch.jobs.size(); ++i)
    if (!job_finished(batch.jobs[i].result_dir)) pending.push_back(i);
  if (!pending.empty()) {
    switch (engine) {
      case EngineKind::local: run_local(batch, pending); break;
      case EngineKind::parallel: run_parallel(batch, pending); break;
      case EngineKind::slurm: run_slurm(batch, pending); break;
    }
  }
  int left = 0;
  for (const Job& job : batch.jobs) left += job_finished(job.result_dir) ? 0 : 1;
  return left;
}

}  // namespace slamperf::sweep
