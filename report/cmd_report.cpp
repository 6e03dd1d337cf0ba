// `slamperf report <outdir> [<outdir> ...] -o <report-dir>`: an HTML page of figures and a
// comparison table, built by the slamperf_report Python package (report/slamperf_report).
// This command finds the package and the interpreter, and exports each run's ground truth
// from its dataset (manifest.json) so the trajectory figures have a reference. The report
// folder follows the rule of every result folder (common/output_dir.h): the package checks and
// replaces it; this command checks it first too, before any export is done.
#include <sys/wait.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/common/output_dir.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

fs::path package_dir() {
  if (const char* env = std::getenv("SLAMPERF_REPORT_DIR")) return env;
  const fs::path installed = SLAMPERF_REPORT_INSTALL_DIR;
  if (fs::exists(installed / "slamperf_report")) return installed;
  return SLAMPERF_REPORT_SOURCE_DIR;  // build tree
}

std::string python() {
  const char* env = std::getenv("SLAMPERF_PYTHON");
  return env && *env ? env : SLAMPERF_PYTHON_DEFAULT;
}

// Runs argv, returns its exit status (stdout/stderr inherited).
int spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env_add = {}) {
  pid_t pid = fork();
  if (pid < 0) throw slamperf::UserError("cannot fork to run " + argv[0]);
  if (pid == 0) {
    for (const auto& e : env_add) putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    std::fprintf(stderr, "slamperf report: error: cannot run %s\n", args[0]);
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Ground truth of a run: groundtruth.tum in the run, else exported from its dataset.
std::string ground_truth_for(const fs::path& run, const fs::path& gt_dir) {
  if (fs::exists(run / "groundtruth.tum")) return {};
  std::ifstream in(run / "manifest.json");
  if (!in) return {};
  nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.contains("dataset") || !m["dataset"].contains("path") ||
      !m["dataset"]["path"].is_string())
    return {};
  const fs::path dataset = m["dataset"]["path"].get<std::string>();
  if (!fs::exists(dataset)) return {};
  fs::create_directories(gt_dir);
  const fs::path out =
      gt_dir / (std::to_string(std::hash<std::string>{}(fs::absolute(run).string())) + ".tum");
  // Our own export-gt; quiet when the dataset has no ground truth.
  const int rc = spawn({"/proc/self/exe", "export-gt", dataset.string(), "-o", out.string()});
  return rc == 0 && fs::exists(out) ? out.string() : std::string{};
}

// A folder `slamperf report` wrote: its index.html has the report's title (templates/).
slamperf::OutputDirKind report_output_kind() {
  slamperf::OutputDirKind kind;
  kind.made_by = "slamperf report";
  kind.markers = "index.html of a slamperf report";
  kind.looks_ours = [](const fs::path& dir) {
    std::ifstream in(dir / "index.html");
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(in.gcount()));
    return head.find("<title>slamperf report</title>") != std::string::npos;
  };
  return kind;
}

// A private temporary folder for the exported ground truth, removed with this object: the
// report folder itself holds only what the report is made of.
class TempFolder {
 public:
  TempFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/slamperf-report-XXXXXX";
    if (!mkdtemp(pattern.data())) throw slamperf::UserError("cannot create a temporary folder in " + pattern);
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

int run_report(slamperf::cli::Invocation& command) {
  command.usage("<run-dir> [<run-dir> ...] -o <report-dir>");
  std::vector<std::string> runs;
  std::string output;
  double target_fps = 30;
  bool overwrite = false;
  command.add_options()(
      "output,o", po::value(&output)->required(), "report directory to write")(
      "overwrite", po::bool_switch(&overwrite), "replace the report directory when it holds an earlier report")(
      "target-fps", po::value(&target_fps)->default_value(30),
      "frame-rate target line in the time figures");
  command.positional("run-dir", po::value(&runs)->composing()->required(), "result directories of slamperf run", -1);
  if (!command.parse()) return 0;
  if (!(target_fps > 0)) throw slamperf::UsageError("--target-fps must be > 0");

  std::vector<fs::path> inputs(runs.begin(), runs.end());
  slamperf::check_output_dir(output, overwrite, report_output_kind(), inputs);

  std::vector<std::string> cmd = {python(), "-m", "slamperf_report", "-o", output,
                                  "--target-fps", std::to_string(target_fps)};
  if (overwrite) cmd.push_back("--overwrite");
  const TempFolder gt_dir;
  for (const auto& r : runs) {
    if (!fs::exists(r)) throw slamperf::UserError(r + ": no such directory");
    cmd.push_back(r);
    const std::string gt = ground_truth_for(r, gt_dir.path());
    if (!gt.empty()) cmd.push_back("--gt=" + r + "=" + gt);
  }
  const int rc = spawn(cmd, {"PYTHONPATH=" + package_dir().string(), "MPLBACKEND=Agg",
                             "PYTHONDONTWRITEBYTECODE=1"});
  if (rc == 127) throw slamperf::UserError("cannot run " + python() +
                                           " (install python3-matplotlib python3-numpy "
                                           "python3-jinja2: scripts/install-deps.sh)");
  return rc;
}

}  // namespace

SLAMPERF_COMMAND("report", "HTML report with figures comparing result directories", run_report);
