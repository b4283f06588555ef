#include "render/offscreen_display.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>

namespace pneuma::render {

namespace {

pid_t g_xvfb = -1;

void stop_xvfb() {
  if (g_xvfb > 0) {
    ::kill(g_xvfb, SIGTERM);
    ::waitpid(g_xvfb, nullptr, 0);
    g_xvfb = -1;
  }
}

}  // namespace

bool ensure_display(std::string& why_not) {
  if (const char* d = std::getenv("DISPLAY"); d && *d) return true;
  if (g_xvfb > 0) return true;
  const char* xvfb = "/usr/bin/Xvfb";
  if (::access(xvfb, X_OK) != 0) {
    why_not = "no X display and no Xvfb (install the Debian package xvfb)";
    return false;
  }
  // Xvfb picks a free display itself and writes its number to a pipe (-displayfd): no race
  // with other Pneuma processes starting their own server at the same moment (choosing a
  // number here and waiting for its socket could connect to another process's server, which
  // vanishes when that process exits).
  int fds[2];
  if (::pipe(fds) != 0) {
    why_not = "cannot start Xvfb (no pipe)";
    return false;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::close(fds[0]);
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    const std::string fd = std::to_string(fds[1]);
    ::execl(xvfb, xvfb, "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    why_not = "cannot start Xvfb";
    return false;
  }
  g_xvfb = pid;
  std::atexit(stop_xvfb);
  // the display number, then a newline, once the server accepts connections
  std::string number;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (;;) {
    pollfd p{fds[0], POLLIN, 0};
    const int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count());
    if (left <= 0 || ::poll(&p, 1, left) <= 0) {
      ::close(fds[0]);
      why_not = "Xvfb did not start within 10 s";
      return false;
    }
    char c = 0;
    if (::read(fds[0], &c, 1) != 1) {
      ::close(fds[0]);
      g_xvfb = -1;
      why_not = "Xvfb exited at start";
      return false;
    }
    if (c == '\n') break;
    number += c;
  }
  ::close(fds[0]);
  const std::string name = ":" + number;
  ::setenv("DISPLAY", name.c_str(), 1);
  return true;
}

}  // namespace pneuma::render
