#include "render/offscreen_display.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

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

bool socket_exists(int display) {
  return std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(display));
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
  // A display number unlikely to clash: derived from the pid, skipping ones in use.
  int display = 100 + static_cast<int>(::getpid() % 800);
  while (socket_exists(display) || std::filesystem::exists("/tmp/.X" + std::to_string(display) + "-lock")) ++display;
  const std::string name = ":" + std::to_string(display);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    ::execl(xvfb, xvfb, name.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  if (pid < 0) {
    why_not = "cannot start Xvfb";
    return false;
  }
  g_xvfb = pid;
  std::atexit(stop_xvfb);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!socket_exists(display)) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      g_xvfb = -1;
      why_not = "Xvfb exited at start";
      return false;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      why_not = "Xvfb did not start within 10 s";
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::setenv("DISPLAY", name.c_str(), 1);
  return true;
}

}  // namespace pneuma::render
