// Inputs of the explorer's tests: a generated RGB-D sequence long enough that its first 12
// frames barely move (so the test-tradeoff plugin's wobble decides the ATE), and helpers to
// run `slamperf explore` and read trials.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/test_support.h"

namespace slamperf::test {

// 600 frames of 32x24 with ground truth and a ground-truth cloud; each trial runs 12 of them.
const std::filesystem::path& explore_sequence();
// The same without a ground-truth cloud (rer cannot be measured).
const std::filesystem::path& explore_sequence_without_cloud();

// `slamperf explore -i <sequence> -a <test-tradeoff> -o <dir> <args> -- --frames 12`.
std::string explore_args(const std::filesystem::path& dir, const std::string& args);
CommandResult explore(const std::filesystem::path& dir, const std::string& args);

// trials.csv as rows of fields (the header first).
std::vector<std::vector<std::string>> read_trials(const std::filesystem::path& dir);
// The value of column `name` in `row` of `table`.
std::string field(const std::vector<std::vector<std::string>>& table, size_t row, const std::string& name);

}  // namespace slamperf::test
