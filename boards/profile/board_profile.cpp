#include "boards/profile/board_profile.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <set>

#include "runner/common/error.h"

namespace slamperf::boards {

namespace {

std::string need_string(const YAML::Node& node, const char* key, const std::string& where) {
  if (!node[key] || !node[key].IsScalar())
    throw UserError(where + ": missing or non-text '" + key + "'");
  return node[key].as<std::string>();
}

power::SensorRule parse_rule(const YAML::Node& n, const std::string& rail, const std::string& parent,
                             const std::string& where) {
  power::SensorRule r;
  r.rail = rail;
  r.parent = parent;
  r.driver = need_string(n, "driver", where);
  if (n["address"]) r.address = n["address"].as<int>();
  if (n["label"]) r.label = n["label"].as<std::string>();
  if (n["period_s"]) r.period_s = n["period_s"].as<double>();
  return r;
}

}  // namespace

const Cluster* BoardProfile::cluster(const std::string& wanted) const {
  for (const auto& c : clusters)
    if (c.name == wanted) return &c;
  return nullptr;
}

std::vector<power::SensorRule> BoardProfile::sensor_rules() const {
  std::vector<power::SensorRule> rules;
  for (const auto& r : rails) rules.insert(rules.end(), r.sensors.begin(), r.sensors.end());
  rules.insert(rules.end(), discover.begin(), discover.end());
  return rules;
}

std::vector<int> parse_cpu_list(const std::string& text, const std::string& what) {
  std::set<int> cpus;
  size_t pos = 0;
  auto bad = [&] { return UserError(what + ": bad CPU list '" + text + "' (expected e.g. 0-3,6)"); };
  if (text.empty()) throw bad();
  while (pos <= text.size()) {
    size_t comma = text.find(',', pos);
    std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    size_t dash = item.find('-');
    try {
      size_t used = 0;
      if (dash == std::string::npos) {
        int c = std::stoi(item, &used);
        if (used != item.size() || c < 0) throw bad();
        cpus.insert(c);
      } else {
        size_t u1 = 0, u2 = 0;
        int a = std::stoi(item.substr(0, dash), &u1);
        int b = std::stoi(item.substr(dash + 1), &u2);
        if (u1 != dash || u2 != item.size() - dash - 1 || a < 0 || b < a) throw bad();
        for (int c = a; c <= b; ++c) cpus.insert(c);
      }
    } catch (const std::logic_error&) {
      throw bad();
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return {cpus.begin(), cpus.end()};
}

std::string format_cpu_list(const std::vector<int>& cpus) {
  std::string out;
  for (size_t i = 0; i < cpus.size();) {
    size_t j = i;
    while (j + 1 < cpus.size() && cpus[j + 1] == cpus[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(cpus[i]);
    if (j > i) out += "-" + std::to_string(cpus[j]);
    i = j + 1;
  }
  return out;
}

BoardProfile parse_profile(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw UserError(origin + ": " + e.what());
  }
  BoardProfile p;
  try {
    p.name = need_string(root, "name", origin);
    p.description = need_string(root, "description", origin);
    if (root["arch"]) {
      p.arch = root["arch"].as<std::string>();
      if (p.arch != "aarch64" && p.arch != "armhf")
        throw UserError(origin + ": arch must be aarch64 or armhf (got '" + p.arch + "'; omit it for any host)");
    }
    if (auto d = root["detect"]) {
      if (d["device_tree_model"])
        p.device_tree_models = d["device_tree_model"].as<std::vector<std::string>>();
      if (d["without_sensors"]) p.without_sensors = d["without_sensors"].as<std::string>();
      if (d["fallback"]) p.fallback = d["fallback"].as<bool>();
    }
    for (const auto& c : root["clusters"]) {
      Cluster cl;
      cl.name = need_string(c, "name", origin);
      cl.cpus = parse_cpu_list(need_string(c, "cpus", origin), origin + ": cluster " + cl.name);
      if (c["core"]) cl.core = c["core"].as<std::string>();
      p.clusters.push_back(cl);
    }
    for (const auto& r : root["rails"]) {
      RailSpec rail;
      rail.name = need_string(r, "name", origin);
      const std::string where = origin + ": rail " + rail.name;
      rail.unit = need_string(r, "unit", where);
      if (r["parent"]) rail.parent = r["parent"].as<std::string>();
      if (r["description"]) rail.description = r["description"].as<std::string>();
      for (const auto& s : r["sensors"]) rail.sensors.push_back(parse_rule(s, rail.name, rail.parent, where));
      if (rail.sensors.empty()) throw UserError(where + ": no sensors");
      if (auto sim = r["simulate"]) {
        rail.sim_idle_W = sim["idle_W"].as<double>();
        rail.sim_max_W = sim["max_W"].as<double>();
      }
      p.rails.push_back(rail);
    }
    for (const auto& s : root["discover"]) p.discover.push_back(parse_rule(s, "", "", origin));
    if (auto scope = root["scope_total"]) {
      if (scope["rails"]) p.scope_rails = scope["rails"].as<std::vector<std::string>>();
      if (scope["note"]) p.scope_note = scope["note"].as<std::string>();
    }
  } catch (const YAML::Exception& e) {
    throw UserError(origin + ": " + e.what());
  }
  std::map<std::string, std::string> parent_of;
  for (const auto& r : p.rails) parent_of[r.name] = r.parent;
  for (const auto& r : p.rails)
    if (!r.parent.empty() && !parent_of.count(r.parent))
      throw UserError(origin + ": rail " + r.name + " has unknown parent " + r.parent);
  std::set<std::string> scope(p.scope_rails.begin(), p.scope_rails.end());
  for (const auto& s : p.scope_rails) {
    if (!parent_of.count(s)) throw UserError(origin + ": scope_total names unknown rail " + s);
    // Never add a parent rail to its children: the parent already contains them.
    for (std::string a = parent_of[s]; !a.empty(); a = parent_of[a])
      if (scope.count(a))
        throw UserError(origin + ": scope_total adds " + a + " and its sub-rail " + s);
  }
  return p;
}

const std::vector<BoardProfile>& builtin_profiles() {
  static const std::vector<BoardProfile> profiles = [] {
    std::vector<BoardProfile> out;
    for (const auto& [file, text] : embedded_profile_texts())
      out.push_back(parse_profile(text, "boards/profiles/" + file));
    std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.name < b.name; });
    return out;
  }();
  return profiles;
}

const BoardProfile& find_profile(const std::string& name) {
  std::string known;
  for (const auto& p : builtin_profiles()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw UserError("unknown board '" + name + "' (known: " + known + ")");
}

}  // namespace slamperf::boards
