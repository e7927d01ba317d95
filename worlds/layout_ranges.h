#pragma once
// The ranges SampleSpec draws layout parameters from (uniformly). They are
// documented in docs/worlds.md, "Sampled parameters"; change both together.

#include <array>

namespace hallway::ranges {

inline constexpr std::array<double, 2> kWidth{1.8, 3.0};           // corridor width, m
inline constexpr std::array<double, 2> kArmLength{6.0, 15.0};      // junction centre -> dead end, m
inline constexpr std::array<double, 2> kCeilingHeight{2.4, 3.0};   // m
inline constexpr std::array<double, 2> kCorridorLength{10.0, 20.0};  // layout corridor, m
inline constexpr std::array<double, 2> kDeadEndLength{6.0, 10.0};    // layout deadend, m
inline constexpr std::array<double, 2> kLAngleDeg{60.0, 160.0};      // angle between the two arms
inline constexpr std::array<double, 2> kTStemAngleDeg{60.0, 120.0};  // stem vs the through corridor
inline constexpr std::array<double, 2> kPlusCrossingDeg{60.0, 90.0}; // angle between the two lines
inline constexpr std::array<double, 2> kYGapDeg{60.0, 165.0};        // each of the three gaps
inline constexpr std::array<double, 2> kNetworkShearDeg{60.0, 120.0};  // angle between lattice axes
inline constexpr std::array<double, 2> kNetworkSpacing{8.0, 14.0};     // lattice spacing, m
inline constexpr std::array<double, 2> kStubLength{6.0, 12.0};         // network dead-end stubs, m

}  // namespace hallway::ranges
