#pragma once
// Debian's VTK 9.1 renders through X11 only. When no display is available this starts a
// private Xvfb server for the process (and stops it at exit), so rendering works headless.
#include <string>

namespace pneuma::render {

// Makes sure $DISPLAY names a usable X server; returns false (with a reason) when none can
// be started (for example when xvfb is not installed).
bool ensure_display(std::string& why_not);

// The connection to the private Xvfb (an X11 Display*), or null when $DISPLAY came from the
// user. Every render window uses it instead of opening its own: each connection a window
// opens and closes loads and unloads Mesa's driver, whose small allocations LeakSanitizer
// then reports from an unloaded ("unknown") module.
void* shared_x_display();

}  // namespace pneuma::render
