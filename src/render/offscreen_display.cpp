#include "render/offscreen_display.h"

#include <dlfcn.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include <X11/Xlib.h>

namespace pneuma::render {

namespace {

pid_t g_xvfb = -1;
Display* g_held = nullptr;  // our own connection, held until exit (see start_xvfb)

void stop_xvfb() {
  if (g_held) {
    ::XCloseDisplay(g_held);
    g_held = nullptr;
  }
  if (g_xvfb > 0) {
    ::kill(g_xvfb, SIGTERM);
    ::waitpid(g_xvfb, nullptr, 0);
    g_xvfb = -1;
  }
}

// One Xvfb on display :number, waited for through -displayfd (it writes the number once it
// accepts connections). false when it exits (the number is taken) or does not come up.
bool start_xvfb(const char* xvfb, int number, std::string& why_not) {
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
    const std::string display = ":" + std::to_string(number), fd = std::to_string(fds[1]);
    ::execl(xvfb, xvfb, display.c_str(), "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    why_not = "cannot start Xvfb";
    return false;
  }
  g_xvfb = pid;
  std::string reported;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (;;) {
    pollfd p{fds[0], POLLIN, 0};
    const int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count());
    char c = 0;
    if (left <= 0 || ::poll(&p, 1, left) <= 0 || ::read(fds[0], &c, 1) != 1) {
      ::close(fds[0]);
      stop_xvfb();
      why_not = "Xvfb did not start";
      return false;
    }
    if (c == '\n') break;
    reported += c;
  }
  ::close(fds[0]);
  // Connect once before VTK does (VTK aborts the process when it cannot) and keep that
  // connection open: an X server resets when its last client leaves, and a client connecting
  // during the reset is refused, which is how a render in CI once met a "bad X server
  // connection". -noreset prevents the reset as well; the held connection is belt and braces.
  const std::string name = ":" + reported;
  g_held = ::XOpenDisplay(name.c_str());
  if (!g_held) {
    stop_xvfb();
    why_not = "Xvfb started but took no connection";
    return false;
  }
  ::setenv("DISPLAY", name.c_str(), 1);
  return true;
}

}  // namespace

void* shared_x_display() { return g_held; }

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer: Mesa unloads its software driver before the process's leak check
// runs, so the driver's own small allocations are reported from an "unknown module" and fail
// every stage that renders. Loading the driver first with RTLD_NODELETE keeps it mapped.
namespace {
[[maybe_unused]] const bool g_driver_pinned = [] {
  return ::dlopen("/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", RTLD_NOW | RTLD_NODELETE) != nullptr;
}();
}  // namespace

// VTK 9.1's vtkGeometryFilter leaks a 1-byte array per unstructured grid it characterises
// (vtkGeometryFilterHelper::CharacterizeUnstructuredGrid). LeakSanitizer reads this hook.
extern "C" const char* __lsan_default_suppressions() { return "leak:vtkGeometryFilterHelper::CharacterizeUnstructuredGrid\n"; }
#endif

bool ensure_display(std::string& why_not) {
  if (const char* d = std::getenv("DISPLAY"); d && *d) return true;
  if (g_xvfb > 0) return true;
  const char* xvfb = "/usr/bin/Xvfb";
  if (::access(xvfb, X_OK) != 0) {
    why_not = "no X display and no Xvfb (install the Debian package xvfb)";
    return false;
  }
  // A display number of our own, spread by the process id over 100..899, not the lowest free
  // one: parallel processes (ctest -j) starting and stopping servers on the low numbers could
  // otherwise meet a server whose socket a stopping one has just removed. Taken: the next try.
  std::atexit(stop_xvfb);
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int number = 100 + static_cast<int>((static_cast<unsigned>(::getpid()) * 7919u + static_cast<unsigned>(attempt) * 104729u) % 800u);
    if (start_xvfb(xvfb, number, why_not)) return true;
  }
  why_not += " (8 display numbers tried)";
  return false;
}

}  // namespace pneuma::render
