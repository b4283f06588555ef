#include "core/log.h"

#include <cstdio>

namespace pneuma::log {
namespace {
std::string& program_name() {
  static std::string name = "pneuma";
  return name;
}
int& level() {
  static int v = 1;
  return v;
}
}  // namespace

void set_program(std::string name) { program_name() = std::move(name); }
const std::string& program() { return program_name(); }
void set_verbosity(int v) { level() = v; }
int verbosity() { return level(); }

void write(const char* lvl, const std::string& message) {
  std::fprintf(stderr, "%s: %s%s\n", program_name().c_str(), lvl, message.c_str());
  std::fflush(stderr);
}

}  // namespace pneuma::log
