#pragma once
// Writing a whole sequence directory (docs/sequence-format.md): a route over
// the world's layout graph, rendered frame by frame with exact poses and the
// per-frame truth of what has been observed so far.

#include <filesystem>
#include <string>

#include "renderer/renderer.h"
#include "worlds/world.h"

namespace hallway {

struct SequenceRequest {
  std::string route = "auto";  // "auto" or comma-separated junction ids
  std::uint64_t seed = 0;      // for --route auto and the noise streams
  Backend backend = Backend::kEmbree;
  RenderOptions render;
};

// Renders and writes the sequence; prints progress to stderr. Throws
// InputError for a bad route or an unwritable directory.
void WriteSequence(const World& world, const SequenceRequest& request, const std::filesystem::path& out_dir);

}  // namespace hallway
