#pragma once
// The per-frame truth of a sequence (truth/NNNNNN.json, "hallway.truth/1"):
// the knowledge Psm after the frame, the Aos extracted from it at the true
// robot pose, and the frame's scoring region. TruthTracker produces it frame
// by frame from the complete-knowledge Psm and the camera poses.

#include <string>
#include <vector>

#include "engine/aos/extract_aos.h"
#include "engine/core/json_reader.h"
#include "sim/knowledge.h"
#include "sim/region.h"

namespace hallway {

// The largest frame count (and frame index + 1) a sequence may have.
inline constexpr int kMaxSequenceFrames = 10'000'000;

inline constexpr std::string_view kTruthSchema = "hallway.truth/1";

struct FrameTruth {
  int frame = 0;
  Psm psm;                   // knowledge after this frame
  Aos aos;                   // at the true robot pose
  std::vector<Vec2> region;  // scoring region, counter-clockwise
};

Json ToJson(const FrameTruth& truth);
FrameTruth FrameTruthFromJson(const JsonReader& reader);
FrameTruth ReadFrameTruthFile(const std::filesystem::path& file);

// Everything that shapes the truth of a frame.
struct FrameTruthOptions {
  VisibilityOptions visibility;  // what a frame sees
  KnowledgeOptions knowledge;    // how sightings become a Psm
  RegionOptions region;          // the scoring region
  AosOptions aos;                // the star's extraction
  bool IsValid(std::string* why) const;
  bool operator==(const FrameTruthOptions&) const = default;
};

class TruthTracker {
 public:
  // `complete`: the world's complete-knowledge Psm. Throws InputError for invalid options.
  TruthTracker(const Psm& complete, const PinholeIntrinsics& K, const FrameTruthOptions& options = {});
  // Observes frame `frame` and returns its truth.
  FrameTruth Step(int frame, const Pose2& T_world_robot, const Isometry3& T_world_camera);
  const KnowledgeAccumulator& knowledge() const { return knowledge_; }

 private:
  PinholeIntrinsics K_;
  FrameTruthOptions options_;
  KnowledgeAccumulator knowledge_;
};

}  // namespace hallway
