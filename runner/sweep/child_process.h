// A child program of the sweep (a job's run, GNU parallel): started from an argv (never a
// shell), its stdin from /dev/null, its output appended to a log file or left on ours, and
// killed when we die (a SIGKILLed sweep leaves no engine or job running).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace slamperf::sweep {

// Returns the exit status (128 + signal when killed, 127 when the program is missing).
int run_child(const std::vector<std::string>& argv, const std::filesystem::path& log = {});

}  // namespace slamperf::sweep
