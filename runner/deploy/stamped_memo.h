// Values computed from a file (its SHA-256, its needed libraries, what was staged from it),
// remembered in a JSON file next to the file's size and mtime, so an unchanged file is not read
// again. A missing or damaged memo file only costs the recomputation.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace slamperf::deploy {

class StampedMemo {
 public:
  // keep_unused: entries not looked up this time are written back too (a cache shared by many
  // runs); otherwise only the ones used survive (one bundle's state).
  StampedMemo(std::filesystem::path memo_file, bool keep_unused);

  // The recorded value for `key` when `file` still has the size and mtime it had then.
  std::optional<nlohmann::json> find(const std::string& key, const std::filesystem::path& file);
  void put(const std::string& key, const std::filesystem::path& file, nlohmann::json value);
  // find(), else compute() and put().
  nlohmann::json get(const std::string& key, const std::filesystem::path& file,
                     const std::function<nlohmann::json()>& compute);

  // Writes the memo file (creating its folder); errors are ignored: it is only a shortcut.
  void save() const;

  // {"size", "mtime"} of a file, null when it does not exist.
  static nlohmann::json stamp(const std::filesystem::path& file);

 private:
  std::filesystem::path file_;
  bool keep_unused_;
  nlohmann::json old_ = nlohmann::json::object(), new_ = nlohmann::json::object();
};

}  // namespace slamperf::deploy
