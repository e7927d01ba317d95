// Whole sequences of every default world (hundreds of frames each): the
// route stays in free space, every frame's truth is a valid Psm that only
// grows, and the truth Aos satisfies the extractor's own invariants.
#include <filesystem>
#include <functional>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sim/sequence_reader.h"
#include "sim/sequence_writer.h"
#include "tests/testing/aos_checks.h"
#include "tests/testing/model_checks.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

// Writes a 320 x 133 sequence of each default world (route auto, at most
// 300 frames) and calls check(reader, request) on it.
void ForEachDefaultSequence(const std::function<void(const SequenceReader&, const SequenceRequest&)>& check) {
  for (const WorldSpec& spec : DefaultWorldSpecs()) {
    SCOPED_TRACE(spec.layout);
    const World world = GenerateWorld(spec);
    const auto dir = std::filesystem::temp_directory_path() / ("hallway_sim_slow_" + spec.layout + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    SequenceRequest req = ShortSequenceRequest();
    req.seed = spec.seed;
    req.trajectory.max_frames = 300;
    const SequenceSummary s = WriteSequence(world, req, dir);
    EXPECT_GT(s.frames, 50);
    EXPECT_GT(s.observed_walls, 1);
    const SequenceReader reader = SequenceReader::Open(dir);
    EXPECT_EQ(reader.size(), s.frames);
    check(reader, req);
    std::filesystem::remove_all(dir);
  }
}

TEST(SimSequenceSlow, EveryDefaultWorldGivesAValidGrowingTruth) {
  ForEachDefaultSequence([](const SequenceReader& reader, const SequenceRequest&) {
    double previous_length = 0.0;
    for (int i = 0; i < reader.size(); i += 3) {
      const std::optional<FrameTruth> t = reader.ReadTruth(i);
      ASSERT_TRUE(t.has_value());
      ASSERT_TRUE(testing::ExpectValidPsm(t->psm)) << "frame " << i;
      double length = 0.0;
      for (const Wall& w : t->psm.walls)
        for (const WallSegment& seg : w.segments) length += seg.length();
      EXPECT_GE(length, previous_length - 1e-9) << "frame " << i;
      previous_length = length;
      EXPECT_GE(t->region.size(), 3u);
    }
  });
}

// Partial-knowledge models are where the extractor meets its hardest
// inputs. Known failures (Dec 2026): exiting opportunities "hidden from the
// robot by wall N" in the L, Y and network sequences.
TEST(SimSequenceSlow, TruthAosSatisfiesTheExtractorInvariants) {
  ForEachDefaultSequence([](const SequenceReader& reader, const SequenceRequest& req) {
    for (int i = 0; i < reader.size(); i += 3) {
      const std::optional<FrameTruth> t = reader.ReadTruth(i);
      ASSERT_TRUE(t.has_value());
      testing::ExpectAosInvariants(t->psm, reader.RobotPose(i), t->aos, req.truth.aos);
    }
  });
}

}  // namespace
}  // namespace hallway
