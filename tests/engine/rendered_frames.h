#pragma once
// A few rendered frames of a default world along its auto route, shared by
// the engine's stage tests: images for the engine, and depth, labels and the
// complete truth for the tests' own checks (the engine never sees those).

#include <vector>

#include "engine/geometry/camera.h"
#include "engine/model/psm.h"
#include "engine/vision/frame.h"
#include "renderer/renderer.h"

namespace hallway::testing {

struct RenderedFrame {
  EngineFrame frame;  // what the engine reads
  RenderedImage images;
};

struct RenderedRun {
  Psm truth;  // complete knowledge
  PinholeIntrinsics K;
  std::vector<RenderedFrame> frames;
};

// Frames [first, first + count) of the auto route of default world `layout`
// (e.g. "T"), every `step` frames, at `width` pixels wide (82 degrees).
RenderedRun RenderDefaultWorld(const std::string& layout, int first, int count, int step = 1, int width = 482);

}  // namespace hallway::testing
