#include "sim/sequence_request.h"

namespace hallway {

bool SequenceRequest::IsValid(std::string* why) const {
  std::string w;
  auto fail = [&](const std::string& prefix) {
    if (why) *why = prefix + w;
    return false;
  };
  if (!render.IsValid(&w)) return fail("render: ");
  if (!trajectory.IsValid(&w)) return fail("trajectory: ");
  if (!rig.IsValid(&w)) return fail("rig: ");
  if (!noise.IsValid(&w)) return fail("noise: ");
  if (!truth.IsValid(&w)) return fail("truth: ");
  w = "must be in [0, 9]";
  if (png_compression < 0 || png_compression > 9) return fail("png_compression ");
  w = "must be in [1, 64]";
  if (queue_frames < 1 || queue_frames > 64) return fail("queue_frames ");
  return true;
}

}  // namespace hallway
