// Result files on a full disk or past a file-size limit: the fault is named (file and reason),
// what was measured before stays parseable (no torn row), and summary.json says "failed".
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "runner/common/checked_file.h"
#include "runner/common/error.h"
#include "runner/run/results_writer.h"
#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;
using slamperf::AppendFile;

namespace {

// A small tmpfs mounted over a temporary folder for the test's lifetime (needs root, as in CI).
class SmallTmpfs {
 public:
  explicit SmallTmpfs(const fs::path& dir, const char* size) : dir_(dir) {
    if (mount("tmpfs", dir.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, (std::string("size=") + size).c_str()) == 0)
      mounted_ = true;
    else
      why_ = std::strerror(errno);
  }
  ~SmallTmpfs() {
    if (mounted_) umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string why_;
};

size_t lines_of(const fs::path& p) {
  const std::string s = read_file(p);
  return static_cast<size_t>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST(WriteFaults, AppendFileKeepsOnlyWholeRecordsOnAFullTmpfs) {
  TempDir dir;
  SmallTmpfs fs_(dir.path(), "16k");
  if (!fs_.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (" << fs_.why() << "; needs root)";
  const std::string record(100, 'x');
  AppendFile f;
  ASSERT_TRUE(f.open(dir / "rows.csv", true)) << f.error();
  size_t written = 0;
  while (f.append(record + "\n")) ++written;
  EXPECT_GT(written, 10u);
  EXPECT_LT(written, 200u);
  EXPECT_EQ(f.error(), "cannot write '" + (dir / "rows.csv").string() + "': " + std::strerror(ENOSPC));
  EXPECT_FALSE(f.append("more\n")) << "writes go on after a fault";
  f.close();
  EXPECT_EQ(fs::file_size(dir / "rows.csv"), written * 101) << "a torn record was left";
}

TEST(WriteFaults, AtomicWriteNamesTheFileAndKeepsTheOldOneOnAFullTmpfs) {
  TempDir dir;
  SmallTmpfs fs_(dir.path(), "16k");
  if (!fs_.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (" << fs_.why() << "; needs root)";
  const fs::path p = dir / "summary.json";
  slamperf::write_file_atomic(p, "{\"status\": \"running\"}\n");
  try {
    slamperf::write_file_atomic(p, std::string(64 * 1024, ' '));
    FAIL() << "64 KiB fitted into a 16 KiB tmpfs";
  } catch (const slamperf::UserError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + p.string() + "': " + std::strerror(ENOSPC));
  }
  EXPECT_EQ(read_file(p), "{\"status\": \"running\"}\n");
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp")) << "the temporary file keeps the disk full";
}

TEST(WriteFaults, ResultsWriterReportsTheFileAndTheReason) {
  TempDir dir;
  fs::create_symlink("/dev/full", dir / "frames.csv");
  slamperf::run::ResultsWriter writer(dir.path(), {}, false, false);
  EXPECT_EQ(writer.error(), "cannot write '" + (dir / "frames.csv").string() + "': " + std::strerror(ENOSPC));
  writer.begin_algorithm("a", {}, {}, 1);
  writer.end_algorithm();
}

// A phases file that cannot be written fails the writing like frames.csv: the error names it,
// and the frame goes into none of the files.
TEST(WriteFaults, APhasesFileThatCannotBeWrittenKeepsTheFrameOutOfEveryFile) {
  TempDir dir;
  fs::create_symlink("/dev/full", dir / "a.phases.csv");
  slamperf::run::ResultsWriter writer(dir.path(), {"papi_X"}, false, false);
  const std::string header = read_file(dir / "frames.csv");
  EXPECT_EQ(std::count(header.begin(), header.end(), '\n'), 1) << header;
  EXPECT_NE(header.find(",qw,papi_X\n"), std::string::npos) << header;
  writer.begin_algorithm("a", {"work"}, {"papi_X"}, 1);
  EXPECT_EQ(writer.error(), "cannot write '" + (dir / "a.phases.csv").string() + "': " + std::strerror(ENOSPC));
  slamperf::run::FrameRecordWire record{};
  record.T_world_body[0] = record.T_world_body[5] = record.T_world_body[10] = record.T_world_body[15] = 1;
  const int64_t values[2] = {1000, 7};
  writer.frame(record, {values, 1}, {values + 1, 1});
  writer.end_algorithm();
  EXPECT_EQ(read_file(dir / "frames.csv"), header);
  EXPECT_EQ(read_file(dir / "a.tum"), "");
  EXPECT_EQ(writer.frames_written(), 0);
}

// A file-size limit (ulimit -f) stops frames.csv mid-run while manifest.json and summary.json
// still fit: the run says which file failed and why, summary.json says "failed" with it, and
// frames.csv and the trajectory hold the same complete rows.
TEST(WriteFaults, RunPastAFileSizeLimitFailsWithTheReasonAndKeepsWholeRows) {
  TempDir out;
  const fs::path dir = out / "res";
  const auto r = run_command("ulimit -f 16 && exec '" + slamperf_exe().string() + "' run -i '" +
                             long_rgbd_sequence().string() + "' -a test-noop -a test-noop=second -o '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string why = "cannot write '" + (dir / "frames.csv").string() + "': " + std::strerror(EFBIG);
  EXPECT_NE(r.err.find(why), std::string::npos) << r.err;

  const auto frames = read_frames(dir / "frames.csv");  // throws on a torn row
  EXPECT_GT(frames.rows.size(), 10u);
  EXPECT_LT(frames.rows.size(), 150u);
  EXPECT_EQ(lines_of(dir / "test-noop.tum"), frames.rows.size());

  const auto summary = read_json(dir / "summary.json");
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_NE(summary["error"].get<std::string>().find(why), std::string::npos) << summary["error"];
  EXPECT_EQ(algorithm_block(summary, "test-noop")["status"], "failed");
  EXPECT_NE(algorithm_block(summary, "test-noop")["error"].get<std::string>().find(
                "hold its first " + std::to_string(frames.rows.size()) + " frames"),
            std::string::npos)
      << algorithm_block(summary, "test-noop")["error"];
  EXPECT_EQ(algorithm_block(summary, "second")["status"], "failed");
  EXPECT_EQ(algorithm_block(summary, "second")["frames"]["processed"], 0);
  EXPECT_FALSE(read_json(dir / "manifest.json")["finished_utc"].is_null());

  // `slamperf summary` shows the failure and fails too.
  const auto s = run_slamperf("summary '" + dir.string() + "'");
  EXPECT_EQ(s.exit_code, 3) << s.out << s.err;
  EXPECT_NE(s.out.find("run failed: " + why), std::string::npos) << s.out;
}

// A concurrent phases file that cannot be written fails the writing like the others, named.
TEST(WriteFaults, AConcurrentPhasesFileThatCannotBeWrittenIsNamed) {
  TempDir dir;
  fs::create_symlink("/dev/full", dir / "a.concurrent.csv");
  slamperf::run::ResultsWriter writer(dir.path(), {}, false, false);
  writer.begin_algorithm("a", {"mapping"}, {}, 1);
  EXPECT_EQ(writer.error(), "");
  writer.concurrent({0, 0, 0, 1000}, "mapping");
  EXPECT_EQ(writer.error(), "cannot write '" + (dir / "a.concurrent.csv").string() + "': " + std::strerror(ENOSPC));
  writer.concurrent({1, 0, 0, 1000}, "mapping");  // nothing more is written
  writer.end_algorithm();
}

TEST(WriteFaults, ConcurrentPhaseRowsAreWrittenAsTheyArrive) {
  TempDir dir;
  slamperf::run::ResultsWriter writer(dir.path(), {}, false, false);
  writer.begin_algorithm("a", {"track", "local,mapping"}, {}, 1);
  EXPECT_FALSE(fs::exists(dir / "a.concurrent.csv")) << "created with its first row";
  writer.concurrent({4, 1, 0, 1500000000}, "local,mapping");
  EXPECT_EQ(read_file(dir / "a.concurrent.csv"), "frame,phase,seconds\n4,\"local,mapping\",1.5\n");
  writer.end_algorithm();
  EXPECT_EQ(writer.error(), "");
}
