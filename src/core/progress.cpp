#include "core/progress.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

#include "core/log.h"

namespace pneuma {

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

std::string format_duration(double seconds) {
  if (seconds < 60) return fmt::format("{:.1f} s", seconds);
  const auto s = static_cast<long>(seconds + 0.5);
  if (s < 3600) return fmt::format("{} min {:02} s", s / 60, s % 60);
  return fmt::format("{} h {:02} min", s / 3600, (s % 3600) / 60);
}

Progress::Progress(std::string task, std::int64_t total)
    : task_(std::move(task)), total_(total > 0 ? total : 1), terminal_(stderr_is_terminal()),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

Progress::~Progress() {
  if (!finished_ && terminal_) std::fputs("\n", stderr);
}

void Progress::update(std::int64_t done, const std::string& detail) {
  if (log::verbosity() < 1) return;
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  const int decile = static_cast<int>(10 * done_ / total_);
  if (terminal_) {
    if (now - last_draw_ < std::chrono::milliseconds(100)) return;
    draw(detail, false);
  } else if (decile != last_decile_) {
    last_decile_ = decile;
    draw(detail, true);
  }
  last_draw_ = now;
}

void Progress::finish(const std::string& detail) {
  if (finished_) return;
  finished_ = true;
  if (log::verbosity() < 1) return;
  // A plain log already has its 100 % line when the last update reached the total.
  if (!terminal_ && done_ >= total_ && last_decile_ == 10 && detail.empty()) return;
  done_ = total_;
  draw(detail, true);
}

void Progress::draw(const std::string& detail, bool final_line) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = static_cast<double>(done_) / static_cast<double>(total_);
  std::string line;
  if (terminal_) {
    const int width = 24;
    const int filled = static_cast<int>(fraction * width);
    line = fmt::format("\r\033[K{} [{}{}] {:3.0f}% {}{}{}", task_, std::string(filled, '#'),
                       std::string(width - filled, '.'), 100 * fraction, format_duration(elapsed),
                       detail.empty() ? "" : "  ", detail);
    if (final_line && done_ >= total_) line += "\n";
  } else {
    line = fmt::format("{}: {:.0f}% ({}/{}) {}{}{}\n", task_, 100 * fraction, done_, total_,
                       format_duration(elapsed), detail.empty() ? "" : "  ", detail);
  }
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace pneuma
