#pragma once
// The colour of each Pneuma tissue label in pictures (alternating shades for neighbouring ribs,
// vertebrae and interspaces, so one can be told from the next).
#include <array>
#include <cstdint>

namespace pneuma::schema {

std::array<std::uint8_t, 3> tissue_colour(int id);  // magenta for an unknown id

}  // namespace pneuma::schema
