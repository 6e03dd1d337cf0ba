#include "runner/run/providers/board_context.h"

namespace po = boost::program_options;

namespace slamperf::run {
namespace {

nlohmann::json cpu_states_json(const std::filesystem::path& root) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : boards::read_cpu_states(root))
    j.push_back({{"cpu", c.cpu}, {"governor", c.governor}, {"cur_khz", c.cur_khz},
                 {"max_khz", c.max_khz}, {"capacity", c.capacity}});
  return j;
}

nlohmann::json temperatures_json(const std::filesystem::path& root) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& t : boards::read_temperatures(root)) j[t.zone] = t.celsius;
  return j;
}

}  // namespace

BoardContext::BoardContext(std::string board, std::filesystem::path sysfs_root, bool given)
    : board_(std::move(board)), sysfs_root_(std::move(sysfs_root)), given_(given) {}

void BoardContext::add_options(po::options_description& o) {
  o.add_options()
      ("board", po::value<std::string>()->value_name("auto|NAME"), "board profile (slamperf boards); default auto")
      ("sysfs-root", po::value<std::string>()->value_name("DIR"), "root of /sys and /proc (default /; a fixture tree in tests)");
}

std::shared_ptr<BoardContext> BoardContext::from_options(const po::variables_map& vm) {
  return std::make_shared<BoardContext>(vm.count("board") ? vm["board"].as<std::string>() : "auto",
                                        vm.count("sysfs-root") ? vm["sysfs-root"].as<std::string>() : "/",
                                        vm.count("board") || vm.count("sysfs-root"));
}

boards::Detection& BoardContext::resolve() {
  if (!detection_) {
    detection_ = boards::detect_board(sysfs_root_, board_, open_readers_);
    cpus_at_start_ = cpu_states_json(sysfs_root_);
    temperatures_at_start_ = temperatures_json(sysfs_root_);
  }
  return *detection_;
}

void BoardContext::record(nlohmann::json& manifest) const {
  if (!detection_) return;
  nlohmann::json& m = manifest["measurements"]["board"];
  m["board"] = detection_->profile->name;
  m["device_tree_model"] = detection_->model;
  m["detection"] = detection_->reason;
  m["sysfs_root"] = sysfs_root_.string();
  m["cpus_at_start"] = cpus_at_start_;
  m["cpus_at_end"] = cpu_states_json(sysfs_root_);
  m["temperatures_at_start"] = temperatures_at_start_;
  m["temperatures_at_end"] = temperatures_json(sysfs_root_);
}

}  // namespace slamperf::run
