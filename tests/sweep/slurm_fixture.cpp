#include "tests/sweep/slurm_fixture.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "tests/deploy/sshd_fixture.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;

namespace slamperf::test {

SlurmFixture::SlurmFixture(const std::vector<std::string>& licences) {
  if (geteuid() != 0) {
    why_ = "a Slurm cluster on this machine needs root (slurmd starts jobs as their user)";
    return;
  }
  for (const char* p : {"/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd"})
    if (!fs::exists(p)) {
      why_ = std::string(p) + " not installed (slurm-wlm, munge)";
      return;
    }
  char tmpl[] = "/tmp/slamperf-slurm-XXXXXX";  // mode 0700: munged refuses a key in a folder others can write
  if (!mkdtemp(tmpl)) {
    why_ = "cannot make a temp dir in /tmp";
    return;
  }
  dir_ = tmpl;
  const fs::path d = dir_;
  fs::create_directories(d / "state");
  fs::create_directories(d / "spool");
  auto key = run_command("dd if=/dev/urandom of='" + (d / "munge.key").string() + "' bs=1024 count=1 2>/dev/null && chmod 600 '" +
                         (d / "munge.key").string() + "'");
  auto munged = run_command("/usr/sbin/munged -f --key-file='" + (d / "munge.key").string() + "' --socket='" +
                            (d / "munge.sock").string() + "' --pid-file='" + (d / "munged.pid").string() + "' --log-file='" +
                            (d / "munged.log").string() + "' --seed-file='" + (d / "munged.seed").string() + "'");
  if (key.exit_code != 0 || munged.exit_code != 0) {
    why_ = "munged did not start: " + munged.err;
    return;
  }
  const std::string host = run_command("hostname").out.substr(0, run_command("hostname").out.find('\n'));
  // A node name of its own: clusters of tests running at the same time stay apart.
  const int slurmd_port = unused_local_port();
  const std::string node = "sweeptest" + std::to_string(slurmd_port);
  std::string lic;
  for (const auto& l : licences) lic += (lic.empty() ? "" : ",") + l + ":1";
  {
    std::ofstream c(d / "slurm.conf");
    c << "ClusterName=slamperftest\nSlurmctldHost=" << host << "(127.0.0.1)\n"
      << "SlurmctldPort=" << unused_local_port() << "\nSlurmdPort=" << slurmd_port << "\n"
      << "AuthType=auth/munge\nAuthInfo=socket=" << (d / "munge.sock").string() << "\nCredType=cred/munge\n"
      << "SlurmUser=root\nSlurmdUser=root\nStateSaveLocation=" << (d / "state").string()
      << "\nSlurmdSpoolDir=" << (d / "spool").string() << "\nSlurmctldPidFile=" << (d / "slurmctld.pid").string()
      << "\nSlurmdPidFile=" << (d / "slurmd.pid").string() << "\nSlurmctldLogFile=" << (d / "slurmctld.log").string()
      << "\nSlurmdLogFile=" << (d / "slurmd.log").string() << "\n"
      << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSchedulerType=sched/builtin\n"
         // schedule at once, not every few seconds (the defaults suit a busy cluster)
         "SchedulerParameters=batch_sched_delay=0,sched_min_interval=0\n"
         "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\nSlurmdParameters=config_overrides\n"
         "ReturnToService=2\nMpiDefault=none\nJobCompType=jobcomp/none\nJobAcctGatherType=jobacct_gather/none\n"
         "AccountingStorageType=accounting_storage/none\n"
      // CPUs beyond the machine's (config_overrides): the licences, not the CPUs, must serialise.
      << "Licenses=" << lic << "\nNodeName=" << node << " NodeHostname=" << host << " NodeAddr=127.0.0.1 CPUs=8 State=UNKNOWN\n"
      << "PartitionName=sweep Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n";
  }
  setenv("SLURM_CONF", (d / "slurm.conf").c_str(), 1);
  const std::string conf = " -f '" + (d / "slurm.conf").string() + "'";
  auto ctld = run_command("/usr/sbin/slurmctld" + conf);
  auto slurmd = run_command("/usr/sbin/slurmd -N " + node + conf);
  if (ctld.exit_code != 0 || slurmd.exit_code != 0) {
    why_ = "slurmctld/slurmd did not start: " + ctld.err + slurmd.err;
    return;
  }
  for (int i = 0; i < 100; ++i) {
    if (run_command("sinfo --noheader --format=%t").out.rfind("idle", 0) == 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  why_ = "the Slurm node did not become idle (" + run_command("tail -3 '" + (d / "slurmd.log").string() + "'").out + ")";
}

void SlurmFixture::stop(const std::string& pid_file) {
  std::ifstream in(dir_ / pid_file);
  pid_t pid = 0;
  if (!(in >> pid) || pid <= 0) return;
  kill(pid, SIGTERM);
  for (int i = 0; i < 100 && kill(pid, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

SlurmFixture::~SlurmFixture() {
  if (dir_.empty()) return;
  if (fs::exists(dir_ / "slurmctld.pid")) run_command("scancel --me 2>/dev/null");
  stop("slurmd.pid");
  stop("slurmctld.pid");
  stop("munged.pid");
  unsetenv("SLURM_CONF");
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

}  // namespace slamperf::test
