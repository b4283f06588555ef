#pragma once
// The contract every fuzz target checks: a reader given any bytes either returns, or throws
// pneuma::Error (the error every program turns into a message and an exit code) whose
// message names the source it was given. Any other exception reaches a user as a message
// that names no file, so it is a defect: the target aborts, and libFuzzer keeps the input.
// Memory errors and undefined behaviour are caught by the sanitizers the fuzz build adds.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/error.h"

namespace pneuma::fuzz {

// At most this many bytes go to a reader: longer inputs only cost time.
inline constexpr std::size_t kMaxInputBytes = 64 * 1024;

template <class Reader>
int check_reader(const std::uint8_t* data, std::size_t size, const std::string& source, Reader&& read) {
  if (size > kMaxInputBytes) return -1;  // not added to the corpus
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const pneuma::Error& e) {
    const std::string what = e.what();
    if (std::getenv("PNEUMA_FUZZ_VERBOSE")) std::fprintf(stderr, "rejected: %s\n", what.c_str());
    if (what.find(source) == std::string::npos) {
      std::fprintf(stderr, "fuzz: the message does not name '%s': %s\n", source.c_str(), what.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: %s escaped as a foreign exception: %s\n", source.c_str(), e.what());
    std::abort();
  }
  return 0;
}

}  // namespace pneuma::fuzz
