// CPU clusters and binding through hwloc: which CPUs `--pin big|little|all|cpus:LIST` means on
// this machine (hwloc CPU kinds first, the board profile's clusters as fallback) and binding
// the algorithm's process to them (docs/power.md, pinning).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace slamperf::power {

struct PinRequest {
  enum class Kind { big, little, all, list } kind = Kind::all;
  std::vector<int> cpus;  // for Kind::list
  std::string text;       // as given, for messages
};

// "big", "little", "all", "cpus:0-3,6"; throws UsageError naming --pin otherwise.
PinRequest parse_pin(const std::string& text);

struct CpuKind {
  std::vector<int> cpus;
  int efficiency = -1;        // hwloc: 0 = most energy-efficient (LITTLE); -1 unknown
  std::string description;    // "FrequencyMaxMHz=2000 LinuxCapacity=1024"
};

class CpuTopology {
 public:
  // This machine (honours HWLOC_XMLFILE / HWLOC_FSROOT like every hwloc program).
  static CpuTopology load_system();
  // A saved topology (tests): binding calls then succeed without touching affinity.
  static CpuTopology load_xml(const std::filesystem::path& xml);
  ~CpuTopology();
  CpuTopology(CpuTopology&&) noexcept;
  CpuTopology& operator=(CpuTopology&&) noexcept;

  std::vector<int> all_cpus() const;       // OS indices of every PU
  std::vector<CpuKind> kinds() const;      // in hwloc order (most efficient first)
  // Binds the calling process (all its threads, and threads it creates later).
  // Returns "" on success, else the reason.
  std::string bind_process(const std::vector<int>& cpus) const;
  std::vector<int> current_binding() const;  // what the process is bound to now

 private:
  struct Impl;
  explicit CpuTopology(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct CpuChoice {
  std::vector<int> cpus;     // where the algorithm runs
  std::vector<int> others;   // the rest: where the sampler should run
  std::string source;        // "hwloc cpukind 1 (...)" or "board profile cluster 'big'"
};

// Profile clusters as (name, cpus). Throws UserError when the request cannot be met (no such
// cluster, CPUs not on this machine).
CpuChoice choose_cpus(const CpuTopology& topology, const PinRequest& request,
                      const std::vector<std::pair<std::string, std::vector<int>>>& profile_clusters,
                      const std::string& board_name);

}  // namespace slamperf::power
