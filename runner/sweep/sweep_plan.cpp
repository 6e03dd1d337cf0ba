#include "runner/sweep/sweep_plan.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "runner/common/error.h"
#include "runner/deploy/remote_target.h"

namespace fs = std::filesystem;

namespace slamperf::sweep {
namespace {

class PlanReader {
 public:
  explicit PlanReader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    fail_line(at.IsDefined() ? at.Mark().line + 1 : 0, what);
  }
  [[noreturn]] void fail_line(int line, const std::string& what) const {
    throw UsageError(file_.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
  }
  // A required, non-empty list under `key`.
  YAML::Node list(const YAML::Node& root, const std::string& key, const std::string& of) const {
    const YAML::Node n = root[key];
    if (!n || !n.IsSequence() || n.size() == 0) fail(n ? n : root, "'" + key + "' must be a non-empty list of " + of);
    return n;
  }
  static int line_of(const YAML::Node& n) { return n.Mark().line + 1; }

  void only_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& where) const {
    if (!map.IsMap()) fail(map, where + " must be a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!known.count(key)) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(kv.first, "unknown key '" + key + "' in " + where + " (known: " + list + ")");
      }
    }
  }
  std::string scalar(const YAML::Node& map, const std::string& key, const std::string& where, bool required) const {
    const YAML::Node n = map[key];
    if (!n) {
      if (required) fail(map, where + " has no '" + key + "'");
      return "";
    }
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, where + "." + key + " must be a non-empty string");
    return n.Scalar();
  }
  void name_like(const YAML::Node& at, const std::string& value, const std::string& what) const {
    static const std::regex ok("[A-Za-z0-9][A-Za-z0-9._-]*");
    if (!std::regex_match(value, ok))
      fail(at, what + " '" + value + "' must be letters, digits, '.', '_' or '-' (it names a folder)");
  }

 private:
  fs::path file_;
};

std::string dataset_name(const fs::path& p) {
  fs::path name = p.filename().empty() ? p.parent_path().filename() : p.filename();
  return name.extension() == ".spseq" ? name.stem().string() : name.string();
}

std::string read_text(const fs::path& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw UsageError(file.string() + ": cannot read the " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node load(const PlanReader& r, const std::string& yaml) {
  try {
    return YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    r.fail_line(e.mark.line + 1, "malformed YAML (" + e.msg + ")");
  }
}

// The `boards:` list of a plan (or of any YAML mapping holding one).
std::vector<PlanBoard> read_boards(const PlanReader& r, const YAML::Node& root) {
  std::vector<PlanBoard> out;
  const YAML::Node boards = r.list(root, "boards", "{name, profile, host[, dest, identity]}");
  std::set<std::string> board_names;
  for (const auto& b : boards) {
    r.only_keys(b, {"name", "profile", "host", "dest", "identity"}, "a board");
    PlanBoard board;
    board.name = r.scalar(b, "name", "a board", true);
    board.profile = r.scalar(b, "profile", "board " + board.name, true);
    board.host = r.scalar(b, "host", "board " + board.name, true);
    if (const std::string dest = r.scalar(b, "dest", "board " + board.name, false); !dest.empty()) board.dest = dest;
    board.identity = r.scalar(b, "identity", "board " + board.name, false);
    board.line = PlanReader::line_of(b);
    r.name_like(b, board.name, "board name");
    if (!board_names.insert(board.name).second) r.fail(b, "two boards are named '" + board.name + "'");
    if (!board.local()) {
      try {
        deploy::parse_remote_target(board.host, board.identity);
      } catch (const UserError& e) {
        r.fail(b["host"], "board " + board.name + ": " + e.what());
      }
    }
    out.push_back(board);
  }
  return out;
}

}  // namespace

SweepPlan parse_plan_text(const std::string& yaml, const fs::path& file) {
  PlanReader r(file);
  const YAML::Node root = load(r, yaml);
  SweepPlan plan;
  plan.file = file;
  if (!root.IsMap()) r.fail_line(1, "the plan must be a mapping with datasets, algorithms and boards");
  r.only_keys(root, {"datasets", "algorithms", "boards", "repeats", "run_options"}, "the plan");
  const fs::path base = file.parent_path();

  const YAML::Node datasets = r.list(root, "datasets", "dataset files or folders");
  std::set<std::string> dataset_names;
  for (const auto& d : datasets) {
    if (!d.IsScalar() || d.Scalar().empty()) r.fail(d, "a dataset must be a path");
    PlanDataset ds{fs::path(d.Scalar()).is_absolute() ? fs::path(d.Scalar()) : base / d.Scalar(), "", PlanReader::line_of(d)};
    ds.name = dataset_name(d.Scalar());
    if (!fs::exists(ds.path)) r.fail(d, "dataset '" + d.Scalar() + "' does not exist (" + ds.path.string() + ")");
    r.name_like(d, ds.name, "dataset name");
    if (!dataset_names.insert(ds.name).second) r.fail(d, "two datasets are named '" + ds.name + "'");
    plan.datasets.push_back(ds);
  }

  const YAML::Node algorithms = r.list(root, "algorithms", "{alias, plugin, params}");
  std::set<std::string> aliases;
  for (const auto& a : algorithms) {
    r.only_keys(a, {"alias", "plugin", "params"}, "an algorithm");
    PlanAlgorithm algo;
    algo.plugin = r.scalar(a, "plugin", "an algorithm", true);
    algo.alias = r.scalar(a, "alias", "an algorithm", false);
    if (algo.alias.empty()) algo.alias = algo.plugin;
    algo.line = PlanReader::line_of(a);
    r.name_like(a, algo.alias, "alias");
    if (!aliases.insert(algo.alias).second) r.fail(a, "two algorithms have the alias '" + algo.alias + "'");
    if (const YAML::Node params = a["params"]) {
      if (!params.IsMap()) r.fail(params, "params of " + algo.alias + " must be a mapping name: value");
      for (const auto& kv : params) {
        std::string value;
        if (kv.second.IsScalar()) {
          value = kv.second.Scalar();
        } else if (kv.second.IsSequence()) {  // a vector parameter: "a,b,c" as -p takes it
          for (const auto& v : kv.second) {
            if (!v.IsScalar()) r.fail(v, "params." + kv.first.Scalar() + " must hold plain values");
            value += (value.empty() ? "" : ",") + v.Scalar();
          }
        } else {
          r.fail(kv.second, "params." + kv.first.Scalar() + " of " + algo.alias + " must be a value or a list");
        }
        algo.params.emplace_back(kv.first.as<std::string>(), value);
      }
    }
    plan.algorithms.push_back(algo);
  }

  plan.boards = read_boards(r, root);

  if (const YAML::Node repeats = root["repeats"]) {
    int n = 0;
    try {
      n = repeats.as<int>();
    } catch (const YAML::Exception&) {
      r.fail(repeats, "repeats must be a whole number >= 1");
    }
    if (n < 1) r.fail(repeats, "repeats must be >= 1 (got " + std::to_string(n) + ")");
    plan.repeats = n;
  }
  if (const YAML::Node options = root["run_options"]) {
    if (!options.IsSequence()) r.fail(options, "run_options must be a list, e.g. [--power]");
    static const std::set<std::string> owned{"-i", "--input", "-a", "--algorithm", "-o", "--output", "--board",
                                             "--overwrite", "-p", "--param", "--progress"};
    for (const auto& o : options) {
      if (!o.IsScalar()) r.fail(o, "run_options must hold plain words");
      const std::string word = o.Scalar();
      if (owned.count(word.substr(0, word.find('='))))
        r.fail(o, "run_options: " + word + " is set by the sweep itself (datasets, algorithms, params, boards, -o)");
      plan.run_options.push_back(word);
    }
  }
  return plan;
}

SweepPlan parse_plan(const fs::path& file) { return parse_plan_text(read_text(file, "plan"), file); }

std::vector<PlanBoard> parse_boards_text(const std::string& yaml, const fs::path& file) {
  PlanReader r(file);
  const YAML::Node root = load(r, yaml);
  if (!root.IsMap()) r.fail_line(1, "the boards file must be a mapping with a 'boards' list");
  return read_boards(r, root);
}

std::vector<PlanBoard> parse_boards_file(const fs::path& file) {
  return parse_boards_text(read_text(file, "boards file"), file);
}

}  // namespace slamperf::sweep
