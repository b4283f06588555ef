#pragma once
// Logging to stderr (data go to files). Each line starts with the program name.
#include <string>

#include <fmt/format.h>

namespace pneuma::log {

void set_program(std::string name);
const std::string& program();
void set_verbosity(int level);  // 0 quiet (errors and warnings), 1 normal, 2 verbose
int verbosity();
void write(const char* level, const std::string& message);

template <typename... Args>
void info(fmt::format_string<Args...> f, Args&&... args) {
  if (verbosity() >= 1) write("", fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void debug(fmt::format_string<Args...> f, Args&&... args) {
  if (verbosity() >= 2) write("", fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
  write("warning: ", fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void error(fmt::format_string<Args...> f, Args&&... args) {
  write("error: ", fmt::format(f, std::forward<Args>(args)...));
}

}  // namespace pneuma::log
