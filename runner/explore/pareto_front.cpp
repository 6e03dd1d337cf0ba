#include "runner/explore/pareto_front.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "runner/common/checked_file.h"
#include "runner/common/error.h"
#include "runner/explore/pagmo_module.h"

namespace slamperf::explore {
namespace {

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k] > b[k]) return false;
    if (a[k] < b[k]) better = true;
  }
  return better;
}

double unoriented(double v, const Objective& o) { return o.maximise ? -v : v; }

}  // namespace

std::vector<size_t> non_dominated(const std::vector<std::vector<double>>& points) {
  std::vector<size_t> front;
  for (size_t i = 0; i < points.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < points.size() && !dominated; ++j) dominated = j != i && dominates(points[j], points[i]);
    if (!dominated) front.push_back(i);
  }
  return front;
}

std::vector<double> oriented(const TrialRow& row, const std::vector<Objective>& objectives) {
  std::vector<double> out;
  for (size_t k = 0; k < objectives.size(); ++k) out.push_back(unoriented(row.values[k].value_or(0), objectives[k]));
  return out;
}

Normalisation normalisation_of(const std::vector<std::vector<double>>& points) {
  Normalisation n;
  if (points.empty()) return n;
  n.ideal = n.nadir = points[0];
  for (const auto& p : points)
    for (size_t k = 0; k < p.size(); ++k) {
      n.ideal[k] = std::min(n.ideal[k], p[k]);
      n.nadir[k] = std::max(n.nadir[k], p[k]);
    }
  return n;
}

double hypervolume(const std::vector<std::vector<double>>& points, const Normalisation& n) {
  if (points.empty()) return 0;
  const size_t m = n.ideal.size();
  std::vector<double> flat, ref(m, kReferenceMargin);
  size_t count = 0;
  for (const auto& p : points) {
    std::vector<double> q(m);
    bool inside = true;
    for (size_t k = 0; k < m; ++k) {
      const double span = n.nadir[k] - n.ideal[k];
      q[k] = span > 0 ? (p[k] - n.ideal[k]) / span : 0;
      inside = inside && q[k] < kReferenceMargin;
    }
    if (!inside) continue;  // beyond the reference point: adds nothing
    flat.insert(flat.end(), q.begin(), q.end());
    ++count;
  }
  double volume = 0;
  char error[512] = "";
  if (pagmo_module().hypervolume(flat.data(), count, m, ref.data(), &volume, error, sizeof error) != 0)
    throw UserError(std::string("explore: hypervolume failed: ") + error);
  return volume;
}

void write_front(const std::filesystem::path& dir, const TrialsTable& table, const std::vector<Objective>& objectives,
                 const std::vector<std::string>& param_names) {
  std::vector<const TrialRow*> feasible;
  std::vector<std::vector<double>> points;
  for (const auto& [id, row] : table.rows())
    if (row.ok) {
      feasible.push_back(&row);
      points.push_back(oriented(row, objectives));
    }
  auto values_of = [&](const TrialRow& row) {
    nlohmann::json v = nlohmann::json::object();
    for (size_t k = 0; k < objectives.size(); ++k)
      v[objectives[k].name] = row.values[k] ? nlohmann::json(*row.values[k]) : nlohmann::json(nullptr);
    return v;
  };
  auto entry = [&](const TrialRow& row) {
    nlohmann::json params = nlohmann::json::object();
    for (size_t i = 0; i < param_names.size(); ++i) params[param_names[i]] = row.params[i];
    return nlohmann::json{{"trial", row.trial}, {"status", row.ok ? "ok" : "infeasible"}, {"reason", row.reason},
                          {"values", values_of(row)}, {"params", params}, {"run_dir", row.run_dir}};
  };
  nlohmann::json j;
  j["schema_version"] = 1;
  j["objectives"] = nlohmann::json::array();
  for (const auto& o : objectives)
    j["objectives"].push_back({{"name", o.name}, {"unit", o.unit}, {"direction", o.maximise ? "maximise" : "minimise"}});
  j["trials"] = table.rows().size();
  j["feasible"] = feasible.size();
  j["infeasible"] = table.rows().size() - feasible.size();
  j["default"] = table.find(0) ? entry(*table.find(0)) : nlohmann::json(nullptr);
  auto front = non_dominated(points);
  std::sort(front.begin(), front.end(), [&](size_t a, size_t b) { return points[a] < points[b]; });
  j["front"] = nlohmann::json::array();
  for (size_t i : front) j["front"].push_back(entry(*feasible[i]));
  const auto n = normalisation_of(points);
  if (points.empty()) {
    j["hypervolume"] = nullptr;
    j["reference_point"] = nullptr;
    j["normalisation"] = nullptr;
  } else {
    j["hypervolume"] = hypervolume(points, n);
    nlohmann::json ref, ideal, nadir;
    for (size_t k = 0; k < objectives.size(); ++k) {
      const auto& o = objectives[k];
      ref[o.name] = unoriented(n.ideal[k] + kReferenceMargin * (n.nadir[k] - n.ideal[k]), o);
      ideal[o.name] = unoriented(n.ideal[k], o);
      nadir[o.name] = unoriented(n.nadir[k], o);
    }
    j["reference_point"] = ref;
    j["reference_point_normalised"] = std::vector<double>(objectives.size(), kReferenceMargin);
    j["normalisation"] = {{"ideal", ideal}, {"nadir", nadir}};
  }
  write_file_atomic(dir / "front.json", j.dump(2) + "\n");
}

}  // namespace slamperf::explore
