#pragma once
// Progress of long work on stderr: a redrawn bar on a terminal, a plain line every 10 %
// (and at the end) otherwise, so logs stay readable.
#include <chrono>
#include <cstdint>
#include <string>

namespace pneuma {

bool stderr_is_terminal();

class Progress {
 public:
  Progress(std::string task, std::int64_t total);
  ~Progress();
  void update(std::int64_t done, const std::string& detail = {});
  void finish(const std::string& detail = {});

 private:
  void draw(const std::string& detail, bool final_line);
  std::string task_;
  std::int64_t total_;
  std::int64_t done_ = 0;
  int last_decile_ = -1;
  bool terminal_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

// "1.2 s", "3 min 04 s", "1 h 02 min".
std::string format_duration(double seconds);

}  // namespace pneuma
