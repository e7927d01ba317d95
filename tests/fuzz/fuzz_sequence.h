#pragma once
// A small real sequence for the fuzz targets and their seeds: three frames
// of the T world of sim_testing.h, written by the sequence writer with its
// fake renderer (no Embree, so fast enough for a fuzz target's start-up).

#include <filesystem>

#include "sim/sequence_writer.h"
#include "sim/sim_testing.h"

namespace hallway::fuzz {

inline void WriteSmallSequence(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  const World world = simtest::TWorld();
  simtest::PsmRenderer renderer(world.truth, 2.5);
  SequenceRequest r;
  r.route = "1,0,3";
  r.rig.intrinsics = simtest::SmallCamera();
  r.trajectory.max_frames = 3;
  r.progress = false;
  WriteSequence(world, r, renderer, dir);
}

}  // namespace hallway::fuzz
