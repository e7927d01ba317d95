#pragma once
// What a simulated sequence is made of: the route, the seed, the renderer
// and its options, the trajectory, the camera rig, the noise and the truth's
// options (read by FrameSource, sim/frame_source.h), and how the sequence
// folder is written (read by SequenceFolderSink, sim/sequence_writer.h).
// JSON beside it: sim/sequence_request_json.h.

#include <cstdint>
#include <string>

#include "renderer/renderer.h"
#include "sim/frame_truth.h"
#include "sim/rig.h"
#include "sim/trajectory.h"

namespace hallway {

struct SequenceRequest {
  std::string route = "auto";  // "auto" or comma-separated junction ids
  std::uint64_t seed = 0;      // for --route auto and the noise streams
  Backend backend = Backend::kEmbree;
  RenderOptions render;
  // Speed, turn rate, frame rate, margin and an optional frame limit.
  TrajectoryOptions trajectory;
  // Intrinsics and mounting.
  CameraRig rig;
  // Image noise, motion blur, noisy odometry (all off by default).
  NoiseOptions noise;
  // Visibility range, endpoint typing, scoring region, AOS extraction.
  FrameTruthOptions truth;
  // zlib level of the PNGs (0-9); 1 is fast and nearly as small.
  int png_compression = 1;
  // Also write depth/NNNNNN.tiff (exact 32-bit float z-depth).
  bool write_float_depth = true;
  // Frames waiting for the writer thread (bounds memory).
  int queue_frames = 3;
  // Progress lines on stderr.
  bool progress = true;
  // out_dir must be new or empty; with `replace` (`render --force`) a
  // sequence already there is removed first (the manifest before the rest).
  // A folder holding anything else is never cleared.
  bool replace = false;
  bool IsValid(std::string* why) const;
  bool operator==(const SequenceRequest&) const = default;
};

}  // namespace hallway
