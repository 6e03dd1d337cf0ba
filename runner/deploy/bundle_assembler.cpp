#include "runner/deploy/bundle_assembler.h"

#include <algorithm>
#include <cctype>
#include <deque>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "runner/common/error.h"
#include "runner/deploy/debug_split.h"
#include "runner/deploy/elf_info.h"
#include "runner/deploy/stamped_memo.h"
#include "runner/run/file_hash.h"

namespace fs = std::filesystem;

namespace slamperf::deploy {
namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A path of the target's root file system, with symlinks followed inside that root (an
// absolute link target means root/target, not the build machine's file).
fs::path resolve_in_root(const fs::path& root, fs::path p) {
  for (int hop = 0; hop < 40; ++hop) {
    std::error_code ec;
    if (!fs::is_symlink(p, ec)) return p;
    fs::path t = fs::read_symlink(p, ec);
    if (ec) return p;
    p = (t.is_absolute() ? root / t.relative_path() : p.parent_path() / t).lexically_normal();
  }
  return p;
}

std::vector<fs::path> library_dirs(const fs::path& root, const std::string& triplet) {
  std::vector<fs::path> dirs;
  for (const char* d : {"lib", "usr/lib"}) {
    if (!triplet.empty()) dirs.push_back(root / d / triplet);
    dirs.push_back(root / d);
  }
  std::error_code ec;
  const fs::path conf = root / "etc/ld.so.conf.d";
  if (fs::is_directory(conf, ec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(conf, ec))
      if (e.path().extension() == ".conf") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::istringstream in(read_all(f));
      for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] == '/') dirs.push_back(root / fs::path(line).relative_path());
    }
  }
  return dirs;
}

// Writes the file `from`, then `transform`ed, to `to` only when the result differs from what
// is there, so unchanged files keep their modification time for rsync.
// The memo (keyed by the staged path, stamped by the source) remembers the staged file's own
// stamp: an unchanged source whose staged copy is untouched is not copied or compared again.
template <typename Transform>
void stage_file(const fs::path& from, const fs::path& to, Transform transform, fs::perms mode, StampedMemo& memo) {
  const std::string key = "staged:" + to.string();
  if (auto staged = memo.find(key, from); staged && *staged == nlohmann::json{{"source", from.string()}, {"stamp", StampedMemo::stamp(to)}})
    return;
  const fs::path tmp = to.string() + ".staging";
  std::error_code ec;
  fs::remove(tmp, ec);
  fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
  if (ec) throw UserError("cannot copy " + from.string() + " into the bundle: " + ec.message());
  fs::permissions(tmp, mode, ec);
  transform(tmp);
  if (fs::exists(to) && fs::file_size(to) == fs::file_size(tmp) && read_all(to) == read_all(tmp)) {
    fs::remove(tmp);
  } else {
    fs::rename(tmp, to);
  }
  memo.put(key, from, {{"source", from.string()}, {"stamp", StampedMemo::stamp(to)}});
}

void stage_text(const std::string& text, const fs::path& to, fs::perms mode) {
  std::error_code ec;
  if (fs::exists(to, ec) && read_all(to) == text) return;
  const fs::path tmp = to.string() + ".staging";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw UserError("cannot write " + tmp.string());
  }
  fs::permissions(tmp, mode);
  fs::rename(tmp, to);
}

std::string glibc_version(const fs::path& libc) {
  const std::string bytes = read_all(libc);
  const std::string key = "release version ";
  size_t pos = bytes.find(key);
  if (pos == std::string::npos) return "unknown";
  pos += key.size();
  size_t end = pos;
  while (end < bytes.size() && (std::isdigit(static_cast<unsigned char>(bytes[end])) || bytes[end] == '.')) ++end;
  std::string v = bytes.substr(pos, end - pos);
  while (!v.empty() && v.back() == '.') v.pop_back();
  return v.empty() ? "unknown" : v;
}

constexpr auto kExec = fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                       fs::perms::others_read | fs::perms::others_exec;
constexpr auto kData = fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read;

}  // namespace

BuildOutputs read_build_outputs(const fs::path& build_dir) {
  const fs::path list = build_dir / "slamperf-bundle.txt";
  if (!fs::is_regular_file(list))
    throw UserError("'" + build_dir.string() + "' is not a configured slamperf build (no slamperf-bundle.txt; "
                    "configure it with cmake --preset <name>)");
  BuildOutputs b;
  b.build_dir = build_dir;
  std::istringstream in(read_all(list));
  for (std::string line; std::getline(in, line);) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "triplet") b.triplet = value;
    else if (key == "sysroot") b.sysroot = value;
    else if (key == "runner") b.runner = value;
    else if (key == "plugin") b.plugins.emplace_back(value);
    else if (key == "module") b.modules.emplace_back(value);
    else if (key == "module_dir") b.module_dir = value;
  }
  if (b.sysroot.empty()) b.sysroot = "/";
  for (const auto& f : [&] { auto v = b.plugins; v.insert(v.end(), b.modules.begin(), b.modules.end()); v.push_back(b.runner); return v; }())
    if (!fs::is_regular_file(f))
      throw UserError("'" + f.string() + "' is missing: build it first (cmake --build " + build_dir.string() +
                      " --target bundle-contents)");
  b.architecture = elf_architecture(b.runner);
  return b;
}

fs::path find_library(const fs::path& root, const std::string& triplet, const std::string& soname,
                      const std::vector<fs::path>& extra_dirs) {
  std::vector<fs::path> dirs = extra_dirs;
  for (auto& d : library_dirs(root, triplet)) dirs.push_back(d);
  for (const auto& d : dirs) {
    fs::path p = resolve_in_root(root, d / soname);
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
  }
  // Debian's alternatives (libblas.so.3 -> /etc/alternatives/...) are made by maintainer
  // scripts, which an unpacked sysroot never ran: look one folder deeper (blas/, lapack/).
  std::error_code ec;
  for (const char* d : {"usr/lib", "lib"}) {
    const fs::path base = root / d / triplet;
    if (!fs::is_directory(base, ec)) continue;
    std::vector<fs::path> subdirs;
    for (const auto& e : fs::directory_iterator(base, ec))
      if (e.is_directory(ec) && !e.is_symlink(ec)) subdirs.push_back(e.path());
    std::sort(subdirs.begin(), subdirs.end());
    for (const auto& sd : subdirs) {
      fs::path p = resolve_in_root(root, sd / soname);
      if (fs::is_regular_file(p, ec)) return p;
    }
  }
  return {};
}

fs::path debug_bundle_dir(const fs::path& out_dir) {
  return out_dir.parent_path() / (out_dir.filename().string() + ".debug");
}

std::string launcher_script(const std::string& loader) {
  return "#!/bin/sh\n"
         "# slamperf bundle launcher (written by `slamperf deploy`; docs/deploy.md). It starts the\n"
         "# bundled runner with the bundled loader and libraries, so the board's own glibc and\n"
         "# libraries, which may be older than the build's, are never used.\n"
         "#   SLAMPERF_BOARD_EMULATOR  command to prefix where the kernel cannot run this architecture\n"
         "#                            and binfmt_misc is not set up (e.g. qemu-aarch64)\n"
         "#   SLAMPERF_PIDFILE         file to write the runner's pid to (slamperf remote stops runs)\n"
         "here=$(cd \"$(dirname \"$0\")/..\" && pwd -P) || exit 1\n"
         "if [ -n \"${SLAMPERF_PIDFILE:-}\" ]; then echo $$ > \"$SLAMPERF_PIDFILE\"; fi\n"
         "exec ${SLAMPERF_BOARD_EMULATOR:-} \"$here/lib/" + loader +
         "\" --library-path \"$here/lib\" --argv0 \"$0\" \"$here/libexec/slamperf\" \"$@\"\n";
}

Bundle assemble_bundle(const BuildOutputs& build, const fs::path& out_dir, const std::string& board) {
  for (const char* d : {"bin", "libexec", "plugins", "lib"}) fs::create_directories(out_dir / d);
  if (!build.modules.empty()) fs::create_directories(out_dir / build.module_dir);
  const std::string interp = elf_interpreter(build.runner);
  if (interp.empty()) throw UserError(build.runner.string() + " has no program interpreter (a static build?)");
  const fs::path loader_src = resolve_in_root(build.sysroot, build.sysroot / fs::path(interp).relative_path());
  if (!fs::is_regular_file(loader_src))
    throw UserError("the loader " + interp + " is not in the sysroot " + build.sysroot.string());
  const std::string loader = fs::path(interp).filename().string();

  std::vector<std::pair<fs::path, std::string>> ours{{build.runner, "libexec/slamperf"}};
  for (const auto& p : build.plugins) ours.emplace_back(p, "plugins/" + p.filename().string());
  for (const auto& m : build.modules) ours.emplace_back(m, build.module_dir + "/" + m.filename().string());
  std::vector<fs::path> own_dirs{build.runner.parent_path()};
  for (const auto& p : build.plugins) own_dirs.push_back(p.parent_path());
  for (const auto& m : build.modules) own_dirs.push_back(m.parent_path());

  // What the last assembly learnt of each file, next to the bundle (not copied to the board).
  StampedMemo memo(out_dir.parent_path() / (out_dir.filename().string() + ".assembly-state.json"), false);
  std::set<std::string> seen{loader};
  std::map<std::string, fs::path> libraries;  // soname -> source
  std::deque<fs::path> queue;
  for (const auto& [src, rel] : ours) queue.push_back(src);
  while (!queue.empty()) {
    const fs::path file = queue.front();
    queue.pop_front();
    if (const std::string arch = elf_architecture(file); arch != build.architecture)
      throw UserError(file.string() + " is " + arch + ", not " + build.architecture + " like the runner");
    const auto needed = memo.get("needed:" + file.string(), file, [&] { return nlohmann::json(elf_needed(file)); });
    for (const auto& soname : needed.get<std::vector<std::string>>()) {
      if (!seen.insert(soname).second) continue;
      fs::path src = find_library(build.sysroot, build.triplet, soname, own_dirs);
      if (src.empty())
        throw UserError("library " + soname + " (needed by " + file.filename().string() + ") is not in the sysroot " +
                        build.sysroot.string() + " (install its :" + build.architecture + " package there)");
      libraries[soname] = src;
      queue.push_back(src);
    }
  }

  const auto as_is = [](const fs::path&) {};
  std::set<std::string> wanted{"bin/slamperf", "lib/" + loader, "BUNDLE.json"};
  // Our files go stripped of debug information; it stays here in the debug bundle, linked by
  // name and CRC (strip before patchelf: patchelf's layout must be the last one written).
  const fs::path debug_dir = debug_bundle_dir(out_dir);
  const std::string objcopy = objcopy_for(build.triplet);
  std::set<fs::path> debug_files;
  for (const auto& [src, rel] : ours) {
    const fs::path debug_file = debug_dir / (rel + ".debug");
    fs::create_directories(debug_file.parent_path());
    stage_file(src, debug_file, [&](const fs::path& f) {
      const fs::path kept = f.string() + ".kept";
      write_debug_file(objcopy, f, kept);
      fs::rename(kept, f);
    }, kData, memo);
    debug_files.insert(debug_file);
    std::string runpath = "$ORIGIN";  // to lib/ from the file's folder (libexec/, plugins/, lib/slamperf/)
    for (auto dir = fs::path(rel).parent_path(); !dir.empty(); dir = dir.parent_path()) runpath += "/..";
    runpath += "/lib";
    stage_file(src, out_dir / rel, [&](const fs::path& f) {
      strip_to_debuglink(objcopy, f, debug_file);
      elf_set_runpath(f, runpath);
    }, kExec, memo);
    wanted.insert(rel);
  }
  stage_file(loader_src, out_dir / "lib" / loader, as_is, kExec, memo);
  for (const auto& [soname, src] : libraries) {
    stage_file(src, out_dir / "lib" / soname, as_is, kData, memo);
    wanted.insert("lib/" + soname);
  }
  stage_text(launcher_script(loader), out_dir / "bin/slamperf", kExec);

  // Files of an earlier bundle that this one no longer has.
  std::vector<fs::path> files, stale;
  for (const auto& e : fs::recursive_directory_iterator(out_dir)) {
    if (!e.is_regular_file() && !e.is_symlink()) continue;
    const std::string rel = fs::relative(e.path(), out_dir).generic_string();
    if (!wanted.count(rel)) stale.push_back(e.path());
    else if (rel != "BUNDLE.json") files.push_back(rel);
  }
  for (const auto& p : stale) fs::remove(p);
  std::sort(files.begin(), files.end());
  uint64_t debug_bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(debug_dir)) {
    if (!e.is_regular_file()) continue;
    if (debug_files.count(e.path())) debug_bytes += e.file_size();
    else fs::remove(e.path());
  }

  Bundle b;
  b.dir = out_dir;
  b.architecture = build.architecture;
  b.loader = loader;
  b.debug_dir = debug_dir;
  b.debug_bytes = debug_bytes;
  std::string listing;
  for (const auto& rel : files) {
    const fs::path f = out_dir / rel;
    listing += rel.generic_string() + " " +
               memo.get("sha256:" + f.string(), f, [&] { return nlohmann::json(run::sha256_file(f)); }).get<std::string>() +
               "\n";
    b.bytes += fs::file_size(out_dir / rel);
  }
  b.files = files.size();
  b.hash = run::sha256_hex(listing.data(), listing.size());
  nlohmann::json libs = nlohmann::json::array();
  for (const auto& [soname, src] : libraries) libs.push_back(soname);
  nlohmann::json plugins = nlohmann::json::array(), modules = nlohmann::json::array();
  for (const auto& p : build.plugins) plugins.push_back(p.filename().string());
  for (const auto& m : build.modules) modules.push_back(build.module_dir + "/" + m.filename().string());
  const fs::path libc = out_dir / "lib/libc.so.6";
  b.info = {{"schema_version", 1},
            {"bundle_hash", b.hash},
            {"architecture", build.architecture},
            {"triplet", build.triplet},
            {"board", board},
            {"loader", loader},
            {"glibc", fs::exists(libc) ? memo.get("glibc:" + libc.string(), libc, [&] { return nlohmann::json(glibc_version(libc)); })
                                           : nlohmann::json("unknown")},
            {"files", b.files},
            {"bytes", b.bytes},
            {"plugins", plugins},
            {"modules", modules},
            {"libraries", libs},
            {"build_dir", fs::absolute(build.build_dir).string()},
            {"sysroot", build.sysroot.string()}};
  stage_text(b.info.dump(2) + "\n", out_dir / "BUNDLE.json", kData);
  memo.save();
  return b;
}

}  // namespace slamperf::deploy
