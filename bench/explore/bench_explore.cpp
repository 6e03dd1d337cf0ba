// bench_explore: `slamperf explore --optimizer nsga2` and `--optimizer tpe` against
// `--optimizer random` at the same budget (40 trials) and seed, on a generated sequence with the test-tradeoff plugin. Each
// pair's hypervolumes share one normalisation (the ideal and nadir of both campaigns'
// feasible trials), so their ratio compares the fronts, not the scales.
#include <unistd.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "runner/explore/pareto_front.h"
#include "runner/explore/trials_table.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

int sh(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// Feasible (fps, ate) of a campaign, minimised (fps negated).
std::vector<std::vector<double>> feasible_points(const fs::path& dir) {
  std::ifstream in(dir / "trials.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> points;
  while (std::getline(in, line)) {
    auto f = slamperf::explore::split_csv_line(line, "trials.csv");
    if (f.at(1) == "ok") points.push_back({-std::stod(f.at(3)), std::stod(f.at(4))});
  }
  return points;
}

}  // namespace

int main(int argc, char** argv) {
  int budget = 40, seeds = 3;
  std::string keep;
  po::options_description desc("usage: bench_explore [--budget N] [--seeds N] [--keep DIR]");
  desc.add_options()("help,h", "show this help")("budget", po::value(&budget), "trials per campaign (default 40)")(
      "seeds", po::value(&seeds), "campaign pairs, seeds 1..N (default 3)")(
      "keep", po::value(&keep), "keep the campaigns in DIR (default: a temporary folder, removed)");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, desc), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << desc << "\n";
    return 0;
  }
  const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path();
  const fs::path slamperf = bin / "slamperf", plugin = bin / ".." / "plugins" / "libtest-tradeoff.so";
  const fs::path work = keep.empty() ? fs::temp_directory_path() / ("bench-explore-" + std::to_string(getpid())) : fs::path(keep);
  fs::create_directories(work);
  const fs::path seq = work / "room.spseq";
  if (!fs::exists(seq) && sh("'" + slamperf.string() + "' generate -o '" + seq.string() +
                             "' --frames 600 --size 32x24 --gt-points 300 --compression none >/dev/null") != 0)
    return 1;
  const std::string space =
      " --space work=20:2000 --space scale=0.01:100:log --space 'mode=plain|precise|fast' --space pyramid=1:4";
  std::printf("bench_explore: test-tradeoff, objectives fps,ate, %d trials per campaign\n", budget);
  std::printf("%-6s %10s %10s %10s %12s %10s\n", "seed", "HV nsga2", "HV tpe", "HV random", "nsga2/random",
              "tpe/random");
  double log_nsga2 = 0, log_tpe = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::vector<std::vector<double>> all;
    std::vector<std::vector<std::vector<double>>> sets;
    for (const char* optimizer : {"nsga2", "tpe", "random"}) {
      const fs::path dir = work / (std::string(optimizer) + "-" + std::to_string(seed));
      const std::string command = "'" + slamperf.string() + "' explore -i '" + seq.string() + "' -a '" + plugin.string() +
                                  "'" + space + " --objectives fps,ate --budget " + std::to_string(budget) +
                                  " --seed " + std::to_string(seed) + " --optimizer " + optimizer + " -o '" +
                                  dir.string() + "' -- --frames 12 >/dev/null";
      if (sh(command) != 0) {
        std::fprintf(stderr, "bench_explore: %s failed\n", command.c_str());
        return 1;
      }
      sets.push_back(feasible_points(dir));
      all.insert(all.end(), sets.back().begin(), sets.back().end());
    }
    const auto n = slamperf::explore::normalisation_of(all);
    const double hv_nsga2 = slamperf::explore::hypervolume(sets[0], n);
    const double hv_tpe = slamperf::explore::hypervolume(sets[1], n);
    const double hv_random = slamperf::explore::hypervolume(sets[2], n);
    std::printf("%-6d %10.4f %10.4f %10.4f %11.2fx %9.2fx\n", seed, hv_nsga2, hv_tpe, hv_random, hv_nsga2 / hv_random,
                hv_tpe / hv_random);
    log_nsga2 += std::log(hv_nsga2 / hv_random);
    log_tpe += std::log(hv_tpe / hv_random);
  }
  std::printf("geometric mean hypervolume ratio: NSGA-II / random %.2fx, TPE / random %.2fx (goal >= 1.2x)\n",
              std::exp(log_nsga2 / seeds), std::exp(log_tpe / seeds));
  if (keep.empty()) fs::remove_all(work);
  return 0;
}
