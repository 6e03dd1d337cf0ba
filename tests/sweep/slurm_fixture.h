// A throwaway Slurm cluster on this machine: munged with a key made here, slurmctld and one
// slurmd with their config, state and logs in a temp dir, one licence per board name, and
// SLURM_CONF pointing at it for this process and its children. Needs root (slurmd runs jobs
// as their user) and slurm-wlm + munge; otherwise why_unavailable() says what is missing.
#pragma once
#include <filesystem>
#include <string>
#include <vector>


namespace slamperf::test {

class SlurmFixture {
 public:
  explicit SlurmFixture(const std::vector<std::string>& licences);
  ~SlurmFixture();
  SlurmFixture(const SlurmFixture&) = delete;
  SlurmFixture& operator=(const SlurmFixture&) = delete;

  bool available() const { return why_.empty(); }
  const std::string& why_unavailable() const { return why_; }

 private:
  void stop(const std::string& pid_file);
  std::filesystem::path dir_;  // short: slurmd's socket paths must stay under 108 characters
  std::string why_;
};

}  // namespace slamperf::test
