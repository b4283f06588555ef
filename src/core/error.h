#pragma once
// Error types shared by every stage and the driver. Each carries the process exit code
// it maps to, so a `main` can translate any failure into a message and a code uniformly.
#include <stdexcept>
#include <string>

namespace pneuma {

enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,  // the work failed: bad input data, a job failed, a solver gave up
  kExitUsage = 2,    // bad command line or configuration: nothing was run
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, int exit_code = kExitFailure)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// A problem with the command line or a configuration file (exit 2).
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(message, kExitUsage) {}
};

// A problem with an input data file (exit 1): the message names the file.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(message, kExitFailure) {}
};

}  // namespace pneuma
