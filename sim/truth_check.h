#pragma once
// What a reader checks of a truth file beyond its syntax: that its AOS is
// the star its own PSM gives at the frame's robot pose (ExtractAos with the
// sequence's AOS options), and that it is the file the sequence's manifest
// recorded (ContentDigest). A truth file edited by hand, taken from another
// frame or from another sequence fails one of them.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/aos/extract_aos.h"
#include "sim/frame_truth.h"

namespace hallway {

// How far two stars may differ and still be the same (m for gateway ends,
// rad for directions): pose.txt rounds the robot's pose to 9 decimals, so a
// star recomputed from it moves by about 1e-9.
inline constexpr double kSameAosTolerance = 1e-6;

// True when `a` and `b` are the same star: the same number of opportunities
// and paths, and a rotation of `b`'s counter-clockwise list under which each
// opportunity has the same type, a psi, p1 and p2 within `tolerance`, and
// the same path pairing (path numbers and +/- naming free, as in ScoreAos).
bool SameAos(const Aos& a, const Aos& b, double tolerance = kSameAosTolerance);

// Why `truth.aos` is not ExtractAos(truth.psm, T_world_robot, options), in
// a few words ("the PSM gives 3 opportunities there, the file's aos 4"), or
// nullopt when it is.
std::optional<std::string> AosContradiction(const FrameTruth& truth, const Pose2& T_world_robot, const AosOptions& options);

// A file's digest as the manifest records it: FNV-1a (64 bits) of its
// bytes, as 16 lower-case hex digits. It tells files apart, not attackers.
std::string ContentDigest(std::string_view bytes);

}  // namespace hallway
