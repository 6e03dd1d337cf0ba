#include "runner/deploy/stamped_memo.h"

#include <fstream>

#include "runner/run/json_file.h"

namespace fs = std::filesystem;

namespace slamperf::deploy {

StampedMemo::StampedMemo(fs::path memo_file, bool keep_unused) : file_(std::move(memo_file)), keep_unused_(keep_unused) {
  std::error_code ec;
  if (file_.empty() || !fs::exists(file_, ec)) return;
  std::ifstream in(file_);
  old_ = nlohmann::json::parse(in, nullptr, false);
  if (!old_.is_object()) old_ = nlohmann::json::object();
}

nlohmann::json StampedMemo::stamp(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec) return nullptr;
  const auto mtime = fs::last_write_time(file, ec);
  if (ec) return nullptr;
  return {{"size", size}, {"mtime", static_cast<int64_t>(mtime.time_since_epoch().count())}};
}

std::optional<nlohmann::json> StampedMemo::find(const std::string& key, const fs::path& file) {
  auto it = old_.find(key);
  if (it == old_.end() || !it->is_object() || !it->contains("value") || (*it)["stamp"] != stamp(file))
    return std::nullopt;
  new_[key] = *it;
  return (*it)["value"];
}

void StampedMemo::put(const std::string& key, const fs::path& file, nlohmann::json value) {
  new_[key] = {{"stamp", stamp(file)}, {"value", std::move(value)}};
}

nlohmann::json StampedMemo::get(const std::string& key, const fs::path& file,
                                const std::function<nlohmann::json()>& compute) {
  if (auto v = find(key, file)) return *v;
  nlohmann::json v = compute();
  put(key, file, v);
  return v;
}

void StampedMemo::save() const {
  if (file_.empty()) return;
  nlohmann::json out = keep_unused_ ? old_ : nlohmann::json::object();
  for (const auto& [k, v] : new_.items()) out[k] = v;
  std::error_code ec;
  fs::create_directories(file_.parent_path(), ec);
  try {
    run::write_json_atomic(file_, out);
  } catch (const std::exception&) {
  }
}

}  // namespace slamperf::deploy
