// Error types shared by every part of the runner.
//
// UserError: bad input from the user or from a file (wrong path, truncated container,
// malformed trajectory). Its message is one line naming the file/offset/option; the CLI prints
// it and exits non-zero. Anything else that escapes is a bug.
#pragma once
#include <stdexcept>
#include <string>

namespace slamperf {

class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message, int exit_code = 1)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// Command-line usage error (exit code 2).
class UsageError : public UserError {
 public:
  explicit UsageError(const std::string& message) : UserError(message, 2) {}
};

// Invariant check for bugs: logs file:line and aborts.
[[noreturn]] void check_failed(const char* file, int line, const char* expr);

}  // namespace slamperf

#define SLAMPERF_CHECK(cond) \
  ((cond) ? static_cast<void>(0) : ::slamperf::check_failed(__FILE__, __LINE__, #cond))
