#pragma once
// Layouts drawn from a sweep family's ranges: the shapes of `hallway gen`
// (worlds/layout_sample.cpp) with the family's widths, angles, lengths and,
// for networks, a rows x cols lattice. Draws that break a rule of the worlds
// (docs/worlds.md, "Validation") are redrawn from the next sub-stream.

#include <cstdint>

#include "engine/core/random.h"
#include "tools/sweep/sweep_spec.h"
#include "worlds/world.h"

namespace hallway::sweep {

// A valid layout of family.layout drawn from `rng` (redrawn from
// rng.Fork(attempt) up to 100 times). Throws InputError when none is valid.
// With family.sampler "default" or "rare" it is the worlds' own draw,
// SampleSpec(layout, seed, kDefaultRanges or kRareRanges).
WorldSpec SampleLayout(const Family& family, std::uint64_t seed, const Rng& rng);

// Relabels every node's kind from its arms (InferNodeKind). Throws
// InputError for a node no kind fits.
void RelabelNodes(WorldSpec& spec);

}  // namespace hallway::sweep
