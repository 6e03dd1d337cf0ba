// `slamperf info`, `validate` and `export-gt` end to end: outputs, exit codes, one-line errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "runner/cloud/ply_reader.h"
#include "runner/dataset/container.h"
#include "runner/dataset/testing/sample_sequence.h"
#include "tests/dataset/corrupt_bytes.h"
#include "tests/support/test_support.h"

namespace ds = slamperf::dataset;
namespace dt = slamperf::dataset::testing;
using slamperf::test::run_slamperf;
using ::testing::HasSubstr;

namespace {

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

TEST(InfoCommand, JsonHasSensorsCountsDurationAndCompression) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.frames = 4;
  spec.writer.compression = ds::Compression::Zstd;
  dt::write_sample(dir / "s.seq", spec);
  auto r = run_slamperf("info --json " + q(dir / "s.seq"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format_version"], 1);
  EXPECT_EQ(j["frame_count"], 4 * 5 + 1);
  EXPECT_EQ(j["file_size"], std::filesystem::file_size(dir / "s.seq"));
  EXPECT_EQ(j["start_ns"], dt::sample_timestamp(0, 0));  // the point cloud at t = 0 is not counted
  EXPECT_EQ(j["end_ns"], dt::sample_timestamp(4, 3));
  EXPECT_NEAR(j["duration_s"].get<double>(), 3 * 0.033333333 + 4e-9, 1e-9);
  EXPECT_TRUE(j["ground_truth"]["trajectory"].get<bool>());
  EXPECT_TRUE(j["ground_truth"]["pointcloud"].get<bool>());
  EXPECT_GT(j["compression_ratio"].get<double>(), 1.0);
  ASSERT_EQ(j["sensors"].size(), 6u);
  const auto& depth = j["sensors"][2];
  EXPECT_EQ(depth["type"], "depth");
  EXPECT_EQ(depth["frame_count"], 4);
  EXPECT_EQ(depth["camera"]["width"], 16);
  EXPECT_EQ(depth["camera"]["pixel_format"], "depth-u16");
  EXPECT_EQ(depth["camera"]["depth_scale"], 5000.0);
  EXPECT_EQ(depth["camera"]["distortion"], "radtan");
  EXPECT_EQ(depth["camera"]["fx"], 517.3);
  EXPECT_EQ(depth["compression"]["zstd"], 4);
  EXPECT_EQ(depth["T_body_sensor"][3], 0.05);
  EXPECT_EQ(j["sensors"][3]["imu"]["gyro_noise_density"], 1.6968e-4);
  EXPECT_EQ(j["sensors"][3]["compression"]["none"], 4);
  EXPECT_EQ(j["metadata"]["source"], "slamperf sample sequence");
}

TEST(InfoCommand, TextNamesSensorsAndGroundTruth) {
  slamperf::test::TempDir dir;
  dt::write_sample(dir / "s.spseq");
  auto r = run_slamperf("info " + q(dir / "s.spseq"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("format version 1"));
  EXPECT_THAT(r.out, HasSubstr("ground truth: trajectory yes, point cloud yes"));
  EXPECT_THAT(r.out, HasSubstr("[2] depth2 (depth, schema 1): 3 frames"));
  EXPECT_THAT(r.out, HasSubstr("depth scale 5000 units per metre"));
}

TEST(InfoCommand, BadInputGivesOneLineAndNonZeroExit) {
  slamperf::test::TempDir dir;
  dt::write_sample(dir / "s.spseq");
  auto bytes = dt::read_bytes(dir / "s.spseq");
  bytes.resize(bytes.size() - 10);
  dt::write_bytes(dir / "cut.spseq", bytes);
  auto r = run_slamperf("info " + q(dir / "cut.spseq"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr((dir / "cut.spseq").string() + ": offset "));
  EXPECT_TRUE(r.out.empty());

  r = run_slamperf("info " + q(dir / "missing.spseq"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("missing.spseq: cannot open"));
  r = run_slamperf("info --bogus " + q(dir / "s.spseq"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bogus"));
  r = run_slamperf("info --json --json " + q(dir / "s.spseq"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = run_slamperf("info");
  EXPECT_EQ(r.exit_code, 2);
  // Option order does not matter.
  EXPECT_EQ(run_slamperf("info " + q(dir / "s.spseq") + " --json").exit_code, 0);
}

// Runs `slamperf <args>` on a FIFO that nobody writes to. A command that blocks opening it is
// let go after 10 s by opening the write end (and `blocked` says so), so the test always ends.
slamperf::test::CommandResult run_on_fifo(const std::string& args, const std::filesystem::path& fifo, bool& blocked) {
  slamperf::test::CommandResult r;
  std::atomic<bool> done{false};
  std::thread command([&] {
    r = run_slamperf(args);
    done = true;
  });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  blocked = !done;
  while (!done) {
    int fd = open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) close(fd);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  command.join();
  return r;
}

TEST(InfoCommand, FifoIsRefusedInsteadOfWaitedFor) {
  slamperf::test::TempDir dir;
  const auto fifo = dir / "pipe.spseq";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::vector<std::string> commands = {"info ", "validate ", "run -a test-noop -o " + q(dir / "out") + " -i "};
  for (const std::string& command : commands) {
    bool blocked = false;
    auto r = run_on_fifo(command + q(fifo), fifo, blocked);
    EXPECT_FALSE(blocked) << command << "waited for a writer";
    EXPECT_EQ(r.exit_code, 1) << command << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_THAT(r.err, HasSubstr(fifo.string() + ": is a FIFO (named pipe), not a regular file")) << command;
  }
}

TEST(ValidateCommand, GoodFilePassesEveryCheck) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.writer.compression = ds::Compression::Lz4;
  dt::write_sample(dir / "s.spseq", spec);
  for (const char* mode : {"", " --stream"}) {
    auto r = run_slamperf("validate " + q(dir / "s.spseq") + mode);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    for (const char* check : {"structure", "index", "ordering", "payload-sizes", "crc", "ground-truth"})
      EXPECT_THAT(r.out, ::testing::ContainsRegex(std::string(check) + " +ok"));
    EXPECT_THAT(r.out, HasSubstr("ok: all 6 checks passed"));
  }
}

TEST(ValidateCommand, CorruptPayloadFailsCrcWithOffset) {
  slamperf::test::TempDir dir;
  dt::write_sample(dir / "s.spseq");
  auto bytes = dt::read_bytes(dir / "s.spseq");
  const uint64_t payload = ds::Container::open(dir / "s.spseq").frame(4).offset;
  bytes[payload] ^= 1;
  dt::write_bytes(dir / "bad.spseq", bytes);
  auto r = run_slamperf("validate " + q(dir / "bad.spseq"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, ::testing::ContainsRegex("crc +FAILED .*bad.spseq: offset " + std::to_string(payload)));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("index +ok"));
  EXPECT_THAT(r.out, HasSubstr("FAILED: 1 of 6 checks"));
  EXPECT_EQ(lines(r.err), 1u) << r.err;
}

TEST(ValidateCommand, TruncatedFileFailsStructure) {
  slamperf::test::TempDir dir;
  dt::write_sample(dir / "s.spseq");
  auto bytes = dt::read_bytes(dir / "s.spseq");
  bytes.resize(200);
  dt::write_bytes(dir / "cut.spseq", bytes);
  auto r = run_slamperf("validate " + q(dir / "cut.spseq"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, ::testing::ContainsRegex("structure +FAILED .*cut.spseq: offset"));
  EXPECT_EQ(lines(r.err), 1u) << r.err;
}

TEST(ExportGtCommand, WritesTumWithExactNineDecimalTimestamps) {
  slamperf::test::TempDir dir;
  {
    ds::ContainerWriter w(dir / "gt.spseq");
    auto gt = w.add_sensor(dt::sample_sensor(ds::SensorType::GtTrajectory));
    ds::PoseSample p{{1.25, -0.5, 3.0}, {0, 0, 0.6, 0.8}};
    std::vector<uint8_t> payload(sizeof p);
    std::memcpy(payload.data(), &p, sizeof p);
    w.add_frame(gt, 1305031102175304000, payload);
    w.add_frame(gt, 1305031102175304001, payload);
    w.finish();
  }
  auto r = run_slamperf("export-gt -o " + q(dir / "traj.tum") + " " + q(dir / "gt.spseq"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slamperf::test::read_file(dir / "traj.tum");
  EXPECT_THAT(text, HasSubstr("\n1305031102.175304000 1.25 -0.5 3 0 0 0.6 0.8\n"));
  EXPECT_THAT(text, HasSubstr("\n1305031102.175304001 1.25 -0.5 3 0 0 0.6 0.8\n"));
  EXPECT_EQ(text[0], '#');
  EXPECT_EQ(lines(text), 4u);
}

TEST(ExportGtCommand, NoGroundTruthAndMissingOutputAreErrors) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.types = {ds::SensorType::Rgb};
  dt::write_sample(dir / "rgb.spseq", spec);
  auto r = run_slamperf("export-gt " + q(dir / "rgb.spseq") + " -o " + q(dir / "t.tum"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("rgb.spseq: no ground-truth trajectory"));
  EXPECT_FALSE(std::filesystem::exists(dir / "t.tum"));
  r = run_slamperf("export-gt " + q(dir / "rgb.spseq"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("output"));
}

TEST(ExportGtCommand, CloudAsPlyAndTrajectoryTogether) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.types = {ds::SensorType::GtTrajectory, ds::SensorType::GtPointCloud};
  const auto sensors = dt::write_sample(dir / "gt.spseq", spec);
  auto r = run_slamperf("export-gt " + q(dir / "gt.spseq") + " -o " + q(dir / "t.tum") + " --cloud " +
                        q(dir / "model.ply"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("40 points of 'gt-pointcloud1' written to"));
  const auto payload = dt::sample_payload(sensors[1], 0);
  std::vector<float> expected(payload.size() / sizeof(float));
  std::memcpy(expected.data(), payload.data(), payload.size());
  EXPECT_EQ(slamperf::cloud::read_ply_vertices(dir / "model.ply"), expected);
  EXPECT_EQ(lines(slamperf::test::read_file(dir / "t.tum")), 2u + spec.frames);

  // Only the trajectory: the cloud is not required, and vice versa.
  spec.types = {ds::SensorType::GtTrajectory};
  dt::write_sample(dir / "traj-only.spseq", spec);
  r = run_slamperf("export-gt " + q(dir / "traj-only.spseq") + " --cloud " + q(dir / "m2.ply"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("traj-only.spseq: no ground-truth point cloud"));
  EXPECT_FALSE(std::filesystem::exists(dir / "m2.ply"));
}

}  // namespace
