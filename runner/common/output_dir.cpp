#include "runner/common/output_dir.h"

#include <system_error>
#include <vector>

#include "runner/common/error.h"

namespace fs = std::filesystem;

namespace slamperf {
namespace {

// True when `p` is `dir` or lies below it (both made absolute and normalised, symlinks resolved
// where they exist).
bool is_within(const fs::path& p, const fs::path& dir) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(p), ec);
  const fs::path d = fs::weakly_canonical(fs::absolute(dir), ec);
  auto ai = a.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++ai) {
    if (di->empty()) continue;  // a trailing separator
    if (ai == a.end() || *ai != *di) return false;
  }
  return true;
}

}  // namespace

OutputDirKind output_kind_marked_by(std::string made_by, std::vector<std::string> files) {
  OutputDirKind kind;
  kind.made_by = std::move(made_by);
  for (size_t i = 0; i < files.size(); ++i)
    kind.markers += (i == 0 ? "" : i + 1 == files.size() ? " or " : ", ") + files[i];
  kind.looks_ours = [files](const fs::path& dir) {
    std::error_code ec;
    for (const auto& f : files)
      if (fs::is_regular_file(dir / f, ec)) return true;
    return false;
  };
  return kind;
}

bool check_output_dir(const fs::path& dir, bool overwrite, const OutputDirKind& kind,
                      const std::vector<fs::path>& inputs) {
  if (dir.empty()) throw UsageError(kind.option + " '': the output directory must not be an empty string");
  const std::string name = "output directory '" + dir.string() + "'";
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return false;
  if (!fs::is_directory(st)) throw UsageError(name + " exists and is not a directory");
  const bool empty = fs::is_empty(dir, ec);
  if (ec) throw UserError("cannot read " + name + ": " + ec.message());
  if (empty) return false;
  if (!overwrite) throw UsageError(name + " is not empty; pass --overwrite to replace it");
  if (!kind.looks_ours(dir))
    throw UsageError(name + " is not empty and is not a " + kind.made_by + " output (no " + kind.markers +
                     "): not replacing it, even with --overwrite");
  for (const auto& input : inputs)
    if (is_within(input, dir))
      throw UsageError(name + " holds the input '" + input.string() + "', which --overwrite would delete");
  return true;
}

void replace_output_dir(const fs::path& dir, const std::vector<std::string>& keep) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) {
    std::vector<fs::path> entries;  // listed first: removing while iterating is unspecified
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      entries.push_back(it->path());
    if (ec) throw UserError("cannot read output directory '" + dir.string() + "': " + ec.message());
    for (const auto& entry : entries) {
      bool kept = false;
      for (const auto& k : keep) kept = kept || entry.filename() == k;
      if (kept) continue;
      fs::remove_all(entry, ec);
      if (ec) throw UserError("cannot remove '" + entry.string() + "' (--overwrite): " + ec.message());
    }
    return;
  }
  fs::create_directories(dir, ec);
  if (ec) throw UserError("cannot create output directory '" + dir.string() + "': " + ec.message());
}

}  // namespace slamperf
