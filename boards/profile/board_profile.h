// Board profiles: the data files in boards/profiles/*.yaml (CPU clusters, rails with units and
// parents, sensor discovery rules, the declared scope of "total" energy). They are compiled
// into the executable so a binary copied to a board needs no data directory.
#pragma once

#include <string>
#include <vector>

#include "power/sensor/discovery.h"

namespace slamperf::boards {

struct Cluster {
  std::string name;      // "big", "little", or the core name on homogeneous boards
  std::vector<int> cpus;
  std::string core;      // "cortex-a15"
};

struct RailSpec {
  std::string name;
  std::string unit;      // "W"
  std::string parent;    // "" if none
  std::string description;
  std::vector<power::SensorRule> sensors;
  double sim_idle_W = 0.1;  // `boards simulate` waveform: idle .. full load
  double sim_max_W = 1.0;
};

struct BoardProfile {
  std::string name;
  std::string description;
  std::string arch;        // userland the board runs: "aarch64", "armhf"; "" = any (linux-host)
  std::vector<std::string> device_tree_models;  // substrings, case-insensitive
  std::string without_sensors;                  // profile to use when none of ours answers
  bool fallback = false;                        // chosen when no device tree matches
  std::vector<Cluster> clusters;
  std::vector<RailSpec> rails;
  std::vector<power::SensorRule> discover;      // dynamic rails (linux-host)
  std::vector<std::string> scope_rails;         // empty: every found rail without a parent
  std::string scope_note;

  const Cluster* cluster(const std::string& name) const;
  // Every rule, rails first, in file order.
  std::vector<power::SensorRule> sensor_rules() const;
};

// Parses one profile; `origin` names the file in errors. Throws UserError on a malformed
// profile, an unknown parent, or a scope that adds a parent rail to its child.
BoardProfile parse_profile(const std::string& yaml_text, const std::string& origin);

// All built-in profiles, sorted by name.
const std::vector<BoardProfile>& builtin_profiles();
// Throws UserError naming the known profiles when `name` is not one.
const BoardProfile& find_profile(const std::string& name);

// "0-3,6" -> {0,1,2,3,6}; throws UserError naming `what` on bad syntax.
std::vector<int> parse_cpu_list(const std::string& text, const std::string& what);
std::string format_cpu_list(const std::vector<int>& cpus);

// (file name, YAML text) of every boards/profiles/*.yaml; generated at build time.
const std::vector<std::pair<std::string, std::string>>& embedded_profile_texts();

}  // namespace slamperf::boards
