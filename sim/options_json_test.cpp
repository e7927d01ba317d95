// The sim options' JSON (each beside its struct): the laws of
// tests/testing/options_json_testing.h for each, and a sequence's manifest
// read back into the very request that wrote it.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/aos/aos_options_json.h"
#include "engine/core/json_reader.h"
#include "sim/frame_truth_options_json.h"
#include "sim/noise_options_json.h"
#include "sim/score_options_json.h"
#include "sim/sequence_request_json.h"
#include "sim/sequence_writer.h"
#include "sim/sim_testing.h"
#include "sim/trajectory_options_json.h"
#include "tests/testing/options_json_testing.h"

namespace hallway {
namespace {

using testing::ExpectOptionsJsonLaws;

TEST(OptionsJson, Trajectory) { ExpectOptionsJsonLaws<TrajectoryOptions>(TrajectoryOptionsFromJson); }
TEST(OptionsJson, Noise) { ExpectOptionsJsonLaws<NoiseOptions>(NoiseOptionsFromJson); }
TEST(OptionsJson, Visibility) { ExpectOptionsJsonLaws<VisibilityOptions>(VisibilityOptionsFromJson); }
TEST(OptionsJson, Knowledge) { ExpectOptionsJsonLaws<KnowledgeOptions>(KnowledgeOptionsFromJson); }
TEST(OptionsJson, Region) { ExpectOptionsJsonLaws<RegionOptions>(RegionOptionsFromJson); }
TEST(OptionsJson, Score) { ExpectOptionsJsonLaws<ScoreOptions>(ScoreOptionsFromJson); }

TEST(OptionsJson, FrameTruthHoldsEveryAosOption) {
  ExpectOptionsJsonLaws<FrameTruthOptions>(FrameTruthOptionsFromJson);
  const Json j = ToJson(FrameTruthOptions{});
  EXPECT_EQ(j["aos"], ToJson(AosOptions{}));
  EXPECT_EQ(j["aos"].size(), 16u);  // every AosOptions field, the three the old manifest dropped among them
  for (const char* key : {"perpendicular_tolerance", "max_gateway_length", "corner_tolerance"}) EXPECT_TRUE(j["aos"].contains(key)) << key;
}

TEST(OptionsJson, SequenceRequest) {
  SequenceRequest r;
  r.route = "0,1,2";
  r.seed = 42;
  r.backend = Backend::kOsmesa;
  r.trajectory.max_frames = 7;
  r.rig.mount.tilt = 0.1;
  r.noise.image_sigma = 2.0;
  r.truth.aos.robot_width = 0.5;
  const Json j = ToJson(r);
  const SequenceRequest back = SequenceRequestFromJson(JsonReader(j, "parameters"));
  EXPECT_TRUE(back == r);
  EXPECT_EQ(ToJson(back), j);
  EXPECT_TRUE(SequenceRequestFromJson(JsonReader(Json::object(), "parameters")) == SequenceRequest{});
  Json bad = j;
  bad["trajectory"]["fps"] = -1;
  EXPECT_THROW((void)SequenceRequestFromJson(JsonReader(bad, "parameters")), InputError);
  bad = j;
  bad["backend"] = "vulkan";
  EXPECT_THROW((void)SequenceRequestFromJson(JsonReader(bad, "parameters")), InputError);
}

TEST(OptionsJson, TheManifestReproducesTheRequest) {
  const World world = simtest::TWorld();
  simtest::PsmRenderer renderer(world.truth, 2.5);
  SequenceRequest r;
  r.route = "1,0,3";
  r.rig.intrinsics = simtest::SmallCamera();
  r.progress = false;
  r.trajectory.max_frames = 3;
  r.trajectory.speed = 0.7;
  r.noise.image_sigma = 1.5;
  r.truth.aos.max_gateway_length = 7.5;
  r.write_float_depth = false;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hallway_manifest_options_test";
  std::filesystem::remove_all(dir);
  (void)WriteSequence(world, r, renderer, dir);
  const Json manifest = ReadJsonFile(dir / "manifest.json");
  EXPECT_TRUE(SequenceRequestFromJson(JsonReader(manifest.at("parameters"), "parameters")) == r) << manifest.at("parameters").dump();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hallway
