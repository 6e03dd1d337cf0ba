// `slamperf summary <outdir>`: the end-of-run table again, from a result directory.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/command_registry.h"
#include "common/error.h"
#include "summary/summary_table.h"

namespace {

int run_summary(const slamperf::cli::Args& args) {
  if (args.size() != 2 || args[1] == "--help" || args[1] == "-h") {
    if (args.size() == 2) {
      std::printf("usage: slamperf summary <outdir>\n");
      return 0;
    }
    throw slamperf::UsageError("usage: slamperf summary <outdir>");
  }
  const std::filesystem::path path = std::filesystem::path(args[1]) / "summary.json";
  std::ifstream in(path);
  if (!in) throw slamperf::UserError(path.string() + ": cannot open (not a slamperf result?)");
  auto summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded()) throw slamperf::UserError(path.string() + ": not valid JSON");
  slamperf::summary::TableStyle style;
  style.color = slamperf::summary::supports_color(stdout);
  std::fputs(slamperf::summary::render_table(summary, style).c_str(), stdout);
  return 0;
}

}  // namespace

SLAMPERF_COMMAND("summary", "print the per-algorithm table of a result directory", run_summary);
