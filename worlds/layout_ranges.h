#pragma once
// The ranges SampleSpec draws layout parameters from (uniformly). They are
// documented in docs/worlds.md, "Sampled parameters"; change both together.
//
// kDefaultRanges are the ranges of `hallway gen --layout` and of the main
// job's worlds (any change moves them). kRareRanges reach what users stress
// (issue 11): branch angles down to the smallest the worlds accept (30 deg)
// and bends of 10 deg, widths from 0.9 to 5 m, stubs of about a metre,
// exact right angles at any rotation, very short dead ends, and networks of
// other shapes than the lattice (jogs with adjacent mouths, two L turns
// joined by a short connector).

#include <array>

namespace hallway {

struct SampleRanges {
  std::array<double, 2> width{1.8, 3.0};            // corridor width, m
  std::array<double, 2> arm_length{6.0, 15.0};      // junction centre -> dead end, m
  std::array<double, 2> ceiling_height{2.4, 3.0};   // m
  std::array<double, 2> corridor_length{10.0, 20.0};  // layout corridor, m
  std::array<double, 2> dead_end_length{6.0, 10.0};   // layout deadend, m
  std::array<double, 2> l_angle_deg{60.0, 160.0};     // angle between the two arms
  std::array<double, 2> t_stem_angle_deg{60.0, 120.0};  // stem vs the through corridor
  std::array<double, 2> plus_crossing_deg{60.0, 90.0};  // angle between the two lines
  std::array<double, 2> y_gap_deg{60.0, 165.0};         // each of the three gaps
  std::array<double, 2> network_shear_deg{60.0, 120.0};  // angle between lattice axes
  std::array<double, 2> network_spacing{8.0, 14.0};      // lattice spacing, m
  std::array<double, 2> stub_length{6.0, 12.0};          // network dead-end stubs, m
  // With this probability an L, T or plus is drawn at exactly 90 degrees
  // (at a random rotation); 0 draws nothing for it (the default stream).
  double right_angle_probability = 0.0;
  // Networks drawn among the lattice, a jog and two L turns joined by a
  // short connector (one draw more); false: always the lattice.
  bool network_shapes = false;
};

inline constexpr SampleRanges kDefaultRanges{};

inline constexpr SampleRanges kRareRanges{
    .width = {0.9, 5.0},
    .arm_length = {6.0, 15.0},
    .ceiling_height = {2.4, 3.0},
    .corridor_length = {10.0, 20.0},
    .dead_end_length = {2.0, 10.0},
    .l_angle_deg = {30.0, 170.0},
    .t_stem_angle_deg = {30.0, 150.0},
    .plus_crossing_deg = {30.0, 90.0},
    .y_gap_deg = {30.0, 165.0},
    .network_shear_deg = {45.0, 135.0},
    .network_spacing = {8.0, 14.0},
    .stub_length = {1.0, 12.0},
    .right_angle_probability = 0.5,
    .network_shapes = true,
};

}  // namespace hallway
