#pragma once
// World generation: layout specs sampled from a seed, and the world (free
// space, exact Psm, mesh, materials) computed from a spec.

#include <cstdint>
#include <string_view>
#include <vector>

#include "worlds/layout_ranges.h"
#include "worlds/world.h"

namespace hallway {

// The layout kinds `hallway gen --layout` accepts.
inline constexpr std::string_view kLayoutKinds[] = {"corridor", "L", "T", "plus", "Y", "deadend", "network"};

// A spec of the given layout kind with every parameter sampled from `seed`
// within the documented ranges (docs/worlds.md). Throws InputError for an
// unknown kind.
WorldSpec SampleSpec(std::string_view layout, std::uint64_t seed);
// The same from other ranges (worlds/layout_ranges.h; kRareRanges for the
// rare layouts property tests and sweeps stress). SampleSpec(layout, seed)
// is SampleSpec(layout, seed, kDefaultRanges), draw for draw.
WorldSpec SampleSpec(std::string_view layout, std::uint64_t seed, const SampleRanges& ranges);

// The free space and complete-knowledge truth a spec describes, without the
// mesh and materials (cheap: for planners, AOS tests, visibility). Throws
// InputError naming the field for an invalid spec (overlapping branches,
// non-positive widths, crossing corridors without a junction, ...).
World GenerateLayout(const WorldSpec& spec);

// GenerateLayout plus the mesh and the baked materials: the full world.
World GenerateWorld(const WorldSpec& spec);

// The default worlds embedded in the binary: one or more of each kind.
std::vector<WorldSpec> DefaultWorldSpecs();

}  // namespace hallway
