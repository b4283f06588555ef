#pragma once
// TotalSegmentator `total` task label ids (see ../shared/data/totalsegmentator/labels_total.tsv).
// The phantom writes these, so it goes through the same import path as real segmentations.
#include <cstdint>
#include <string>

namespace pneuma::ts {

inline constexpr std::uint8_t kSpleen = 1;
inline constexpr std::uint8_t kLiver = 5;
inline constexpr std::uint8_t kStomach = 6;
inline constexpr std::uint8_t kLungUpperLeft = 10;
inline constexpr std::uint8_t kLungLowerLeft = 11;
inline constexpr std::uint8_t kLungUpperRight = 12;
inline constexpr std::uint8_t kLungMiddleRight = 13;
inline constexpr std::uint8_t kLungLowerRight = 14;
inline constexpr std::uint8_t kSmallBowel = 18;
inline constexpr std::uint8_t kHeart = 51;
inline constexpr std::uint8_t kSternum = 116;
inline constexpr std::uint8_t kCostalCartilages = 117;

// Thoracic vertebra T1..T12 -> 43..32; lumbar L1..L5 -> 31..27.
inline constexpr std::uint8_t thoracic_vertebra(int k) { return static_cast<std::uint8_t>(44 - k); }
inline constexpr std::uint8_t lumbar_vertebra(int k) { return static_cast<std::uint8_t>(32 - k); }
// Ribs 1..12: left 92..103, right 104..115. side: +1 left, -1 right.
inline constexpr std::uint8_t rib(int side, int k) { return static_cast<std::uint8_t>((side > 0 ? 91 : 103) + k); }
inline bool is_rib(int id) { return id >= 92 && id <= 115; }
inline bool is_vertebra(int id) { return id >= 26 && id <= 50; }
inline bool is_lung(int id) { return id >= 10 && id <= 14; }

// Name as in labels_total.tsv (for the ids above; "" otherwise).
std::string label_name(int id);

}  // namespace pneuma::ts
