// `slamperf summary <outdir>`: the end-of-run table again, from a result directory.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "runner/cli/command_registry.h"
#include "runner/common/error.h"
#include "runner/summary/summary_table.h"

namespace {

int run_summary(slamperf::cli::Invocation& command) {
  std::string outdir;
  command.usage("<outdir>");
  command.positional("outdir", boost::program_options::value(&outdir)->required(), "result directory of slamperf run");
  if (!command.parse()) return 0;
  const std::filesystem::path path = std::filesystem::path(outdir) / "summary.json";
  std::ifstream in(path);
  if (!in) throw slamperf::UserError(path.string() + ": cannot open (not a slamperf result?)");
  auto summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded()) throw slamperf::UserError(path.string() + ": not valid JSON");
  const std::string status = summary.is_object() && summary.contains("status") && summary["status"].is_string()
                                 ? summary["status"].get<std::string>()
                                 : "";
  if (status.empty() || !summary.contains("algorithms") || !summary["algorithms"].is_array())
    throw slamperf::UserError(path.string() + ": not a slamperf summary (no \"status\" or \"algorithms\")");
  if (summary["algorithms"].empty() && status == "ok")
    throw slamperf::UserError(path.string() + ": holds no algorithm");
  slamperf::summary::TableStyle style;
  style.color = slamperf::summary::supports_color(stdout);
  std::fputs(slamperf::summary::render_table(summary, style).c_str(), stdout);
  // The same statuses as the run that wrote it: 0 ok, 3 failed or stopped, 1 never finished.
  if (status == "ok") return 0;
  std::fprintf(stderr, "slamperf summary: %s: the run %s\n", outdir.c_str(),
               status == "running" ? "did not finish" : status == "interrupted" ? "was interrupted" : "failed");
  return status == "running" ? 1 : 3;
}

}  // namespace

SLAMPERF_COMMAND("summary", "print the per-algorithm table of a result directory", run_summary);
