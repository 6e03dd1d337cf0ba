#include "power/pinning/cpu_topology.h"

#if SLAMPERF_HAVE_HWLOC
#include <hwloc.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <set>

#include "runner/common/error.h"

namespace slamperf::power {

namespace {

std::vector<int> parse_list(const std::string& text) {
  std::set<int> out;
  size_t pos = 0;
  auto bad = [&] { return UsageError("--pin cpus:" + text + ": bad CPU list (expected e.g. cpus:0-3,6)"); };
  if (text.empty()) throw bad();
  while (true) {
    size_t comma = text.find(',', pos);
    std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    size_t dash = item.find('-');
    try {
      size_t u1 = 0, u2 = 0;
      int a = std::stoi(item.substr(0, dash), &u1);
      int b = dash == std::string::npos ? a : std::stoi(item.substr(dash + 1), &u2);
      if (u1 != (dash == std::string::npos ? item.size() : dash) || a < 0 || b < a) throw bad();
      if (dash != std::string::npos && u2 != item.size() - dash - 1) throw bad();
      for (int c = a; c <= b; ++c) out.insert(c);
    } catch (const std::logic_error&) {
      throw bad();
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return {out.begin(), out.end()};
}

#if SLAMPERF_HAVE_HWLOC
std::vector<int> to_vector(hwloc_const_bitmap_t set) {
  std::vector<int> out;
  int i = -1;
  while ((i = hwloc_bitmap_next(set, i)) != -1) out.push_back(i);
  return out;
}
#endif

std::string list_text(const std::vector<int>& cpus) {
  std::string s;
  for (int c : cpus) s += (s.empty() ? "" : ",") + std::to_string(c);
  return s;
}

}  // namespace

PinRequest parse_pin(const std::string& text) {
  PinRequest r;
  r.text = text;
  if (text == "big") r.kind = PinRequest::Kind::big;
  else if (text == "little") r.kind = PinRequest::Kind::little;
  else if (text == "all") r.kind = PinRequest::Kind::all;
  else if (text.rfind("cpus:", 0) == 0) {
    r.kind = PinRequest::Kind::list;
    r.cpus = parse_list(text.substr(5));
  } else {
    throw UsageError("--pin " + text + ": expected big, little, all or cpus:LIST");
  }
  return r;
}

#if SLAMPERF_HAVE_HWLOC
struct CpuTopology::Impl {
  hwloc_topology_t topo = nullptr;
  ~Impl() {
    if (topo) hwloc_topology_destroy(topo);
  }
};


CpuTopology CpuTopology::load_system() {
  auto impl = std::make_unique<Impl>();
  if (hwloc_topology_init(&impl->topo) != 0 || hwloc_topology_load(impl->topo) != 0)
    throw UserError(std::string("hwloc cannot load this machine's topology: ") + std::strerror(errno));
  return CpuTopology(std::move(impl));
}

CpuTopology CpuTopology::load_xml(const std::filesystem::path& xml) {
  auto impl = std::make_unique<Impl>();
  if (hwloc_topology_init(&impl->topo) != 0 || hwloc_topology_set_xml(impl->topo, xml.c_str()) != 0 ||
      hwloc_topology_load(impl->topo) != 0)
    throw UserError("hwloc cannot load topology " + xml.string());
  return CpuTopology(std::move(impl));
}

std::vector<int> CpuTopology::all_cpus() const {
  return to_vector(hwloc_topology_get_topology_cpuset(impl_->topo));
}

std::vector<CpuKind> CpuTopology::kinds() const {
  std::vector<CpuKind> out;
  const int n = hwloc_cpukinds_get_nr(impl_->topo, 0);
  hwloc_bitmap_t set = hwloc_bitmap_alloc();
  for (int k = 0; k < n; ++k) {
    int efficiency = -1;
    unsigned nr_infos = 0;
    struct hwloc_info_s* infos = nullptr;  // owned by the topology
    if (hwloc_cpukinds_get_info(impl_->topo, static_cast<unsigned>(k), set, &efficiency, &nr_infos, &infos, 0) != 0)
      continue;
    CpuKind kind;
    kind.cpus = to_vector(set);
    kind.efficiency = efficiency;
    for (unsigned i = 0; i < nr_infos; ++i)
      kind.description += (kind.description.empty() ? "" : " ") + std::string(infos[i].name) + "=" + infos[i].value;
    out.push_back(kind);
  }
  hwloc_bitmap_free(set);
  return out;
}

std::string CpuTopology::bind_process(const std::vector<int>& cpus) const {
  hwloc_bitmap_t set = hwloc_bitmap_alloc();
  for (int c : cpus) hwloc_bitmap_set(set, static_cast<unsigned>(c));
  int rc = hwloc_set_cpubind(impl_->topo, set, HWLOC_CPUBIND_PROCESS);
  const int err = errno;
  hwloc_bitmap_free(set);
  return rc == 0 ? "" : std::string("hwloc_set_cpubind: ") + std::strerror(err);
}

std::vector<int> CpuTopology::current_binding() const {
  hwloc_bitmap_t set = hwloc_bitmap_alloc();
  std::vector<int> out;
  if (hwloc_get_cpubind(impl_->topo, set, HWLOC_CPUBIND_PROCESS) == 0) out = to_vector(set);
  hwloc_bitmap_free(set);
  return out;
}

#else
struct CpuTopology::Impl {};

CpuTopology CpuTopology::load_system() {
  throw UserError("--pin: slamperf was built without hwloc (libhwloc-dev)");
}
CpuTopology CpuTopology::load_xml(const std::filesystem::path&) {
  throw UserError("--pin: slamperf was built without hwloc (libhwloc-dev)");
}
std::vector<int> CpuTopology::all_cpus() const { return {}; }
std::vector<CpuKind> CpuTopology::kinds() const { return {}; }
std::string CpuTopology::bind_process(const std::vector<int>&) const { return "built without hwloc"; }
std::vector<int> CpuTopology::current_binding() const { return {}; }
#endif

CpuTopology::CpuTopology(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CpuTopology::~CpuTopology() = default;
CpuTopology::CpuTopology(CpuTopology&&) noexcept = default;
CpuTopology& CpuTopology::operator=(CpuTopology&&) noexcept = default;

CpuChoice choose_cpus(const CpuTopology& topology, const PinRequest& request,
                      const std::vector<std::pair<std::string, std::vector<int>>>& profile_clusters,
                      const std::string& board_name) {
  const auto all = topology.all_cpus();
  CpuChoice choice;
  switch (request.kind) {
    case PinRequest::Kind::all:
      choice.cpus = all;
      choice.source = "all CPUs (hwloc)";
      break;
    case PinRequest::Kind::list:
      choice.cpus = request.cpus;
      choice.source = "explicit list";
      break;
    case PinRequest::Kind::big:
    case PinRequest::Kind::little: {
      const bool big = request.kind == PinRequest::Kind::big;
      const auto kinds = topology.kinds();
      if (kinds.size() >= 2) {
        // hwloc lists kinds from most to least energy-efficient: LITTLE first, big last.
        const CpuKind& k = big ? kinds.back() : kinds.front();
        choice.cpus = k.cpus;
        choice.source = std::string("hwloc cpukind ") + (big ? std::to_string(kinds.size() - 1) : "0") +
                        " (efficiency " + std::to_string(k.efficiency) + ", " + k.description + ")";
        break;
      }
      const std::string wanted = big ? "big" : "little";
      std::string names;
      for (const auto& [name, cpus] : profile_clusters) {
        names += (names.empty() ? "" : ", ") + name;
        if (name == wanted) {
          choice.cpus = cpus;
          choice.source = "board profile " + board_name + " cluster '" + wanted + "' (hwloc reports " +
                          std::to_string(kinds.size()) + " CPU kind" + (kinds.size() == 1 ? "" : "s") + ")";
        }
      }
      if (choice.cpus.empty())
        throw UserError("--pin " + wanted + ": hwloc reports " + std::to_string(kinds.size()) +
                        " CPU kind(s) and board " + board_name + " declares no '" + wanted +
                        "' cluster (clusters: " + (names.empty() ? "none" : names) +
                        "); use --pin all or --pin cpus:LIST");
      break;
    }
  }
  for (int c : choice.cpus)
    if (!std::binary_search(all.begin(), all.end(), c))
      throw UserError("--pin " + request.text + ": CPU " + std::to_string(c) +
                      " is not on this machine (CPUs " + list_text(all) + ")");
  std::set_difference(all.begin(), all.end(), choice.cpus.begin(), choice.cpus.end(),
                      std::back_inserter(choice.others));
  return choice;
}

}  // namespace slamperf::power
