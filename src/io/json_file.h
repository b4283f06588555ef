#pragma once
// Reading a JSON input file, with errors that name it.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace pneuma::io {

// Throws InputError naming the file when it cannot be read or is not valid JSON.
nlohmann::json read_json_file(const std::filesystem::path& file);

}  // namespace pneuma::io
