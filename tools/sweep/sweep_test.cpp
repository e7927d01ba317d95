#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "tools/sweep/case_run.h"
#include "tools/sweep/shrink.h"
#include "tools/sweep/summary.h"
#include "tools/sweep/sweep_run.h"
#include "tools/sweep/sweep_spec.h"
#include "worlds/generate.h"
#include "worlds/layout_geometry.h"
#include "worlds/spec_json.h"

namespace hallway::sweep {
namespace {

namespace fs = std::filesystem;

Sweep ExampleSweep(const char* name) { return ReadSweepFile(fs::path(HALLWAY_SOURCE_DIR) / "tools/sweep/examples" / name); }

TEST(SweepSpec, CaseIsAPureFunctionOfSweepAndIndex) {
  const Sweep s = ExampleSweep("rare-layouts.json");
  for (int i : {0, 1, 17, 2099}) EXPECT_EQ(ToJson(SampleCase(s, i)).dump(), ToJson(SampleCase(s, i)).dump()) << i;
  EXPECT_NE(ToJson(SampleCase(s, 0)).dump(), ToJson(SampleCase(s, 10)).dump());  // same family, other seed
  Sweep other = s;
  other.base_seed += 1;
  EXPECT_NE(ToJson(SampleCase(s, 3)).dump(), ToJson(SampleCase(other, 3)).dump());
}

TEST(SweepSpec, EveryFamilyGivesValidWorldsWithinItsRanges) {
  const Sweep s = ExampleSweep("rare-layouts.json");
  const std::size_t f = s.families.size();
  for (int i = 0; i < static_cast<int>(20 * f); ++i) {
    const CaseSpec c = SampleCase(s, i);
    const Family& fam = s.families[static_cast<std::size_t>(i) % f];
    EXPECT_EQ(c.family, fam.name);
    EXPECT_EQ(c.world.layout, fam.layout);
    EXPECT_NO_THROW((void)ComputeLayoutGeometry(c.world)) << i;
    for (const GraphEdge& e : c.world.graph.edges) {
      EXPECT_GE(e.width, fam.width.lo);
      EXPECT_LE(e.width, fam.width.hi);
    }
    EXPECT_GE(c.trajectory.max_frames, fam.frames.lo);
    EXPECT_LE(c.trajectory.max_frames, fam.frames.hi);
    for (const auto& [k, b] : c.bins) {
      EXPECT_GE(b, 0) << k;
      EXPECT_LT(b, kBins) << k;
    }
  }
}

// "sampler": "rare" draws the world as `hallway gen --ranges rare` does.
TEST(SweepSpec, TheRareSamplerIsTheWorldsOwnDraw) {
  const Json j = Json::parse(R"({"schema": "hallway.sweep/1", "name": "rare", "base_seed": 5, "cases": 14, "families": [
      {"name": "Y-rare", "layout": "Y", "sampler": "rare"}, {"name": "net", "layout": "network", "sampler": "default"}]})");
  const Sweep s = SweepFromJson(JsonReader(j, ""));
  for (int i = 0; i < s.cases; ++i) {
    const CaseSpec c = SampleCase(s, i);
    const bool rare = i % 2 == 0;
    EXPECT_EQ(ToJson(c.world).dump(), ToJson(SampleSpec(rare ? "Y" : "network", c.seed, rare ? kRareRanges : kDefaultRanges)).dump()) << i;
    EXPECT_EQ(c.bins.count("min_width"), 0u);  // the worlds' ranges, not the family's
    EXPECT_EQ(c.params.count("min_width"), 1u);
  }
}

TEST(SweepSpec, NetworkSizeFollowsRowsAndCols) {
  Sweep s = ExampleSweep("small.json");
  s.families = {s.families.back()};
  s.families[0].rows = {3, 3};
  s.families[0].cols = {4, 4};
  s.cases = 5;
  for (int i = 0; i < 5; ++i) EXPECT_GE(SampleCase(s, i).world.graph.nodes.size(), 12u);
}

TEST(SweepSpec, CaseFileRoundTrips) {
  const CaseSpec c = SampleCase(ExampleSweep("rare-layouts.json"), 42);
  const Json j = ToJson(c);
  EXPECT_EQ(ToJson(CaseSpecFromJson(JsonReader(j, ""))).dump(), j.dump());
}

TEST(SweepSpec, BadSweepFilesAreRefusedNamingTheField) {
  auto refuse = [](const std::string& text, const std::string& where) {
    const Json j = Json::parse(text);
    try {
      (void)SweepFromJson(JsonReader(j, ""));
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  };
  const std::string head = R"({"schema": "hallway.sweep/1", "name": "x", "base_seed": 1, "cases": 3, )";
  refuse(head + R"("families": []})", "families");
  refuse(head + R"("families": [{"name": "a", "layout": "star"}]})", "families[0].layout");
  refuse(head + R"("families": [{"name": "a", "layout": "L", "width": [3, 1]}]})", "families[0].width");
  refuse(head + R"("families": [{"name": "a", "layout": "L", "widht": 2}]})", "widht");
  refuse(head + R"("families": [{"name": "a", "layout": "L", "rows": 1.5}]})", "rows");
  refuse(head + R"("families": [{"name": "a", "layout": "L"}, {"name": "a", "layout": "T"}]})", "families[1].name");
  refuse(head + R"("families": [{"name": "a", "layout": "L", "sampler": "odd"}]})", "families[0].sampler");
  refuse(head + R"("families": [{"name": "a", "layout": "L", "sampler": "rare", "width": [1, 2]}]})", "families[0].width");
}

TEST(SweepCase, ASmallCasePassesItsTruthChecks) {
  const Sweep s = ExampleSweep("small.json");
  const fs::path dir = fs::temp_directory_path() / "hallway_sweep_case_test";
  fs::remove_all(dir);
  const CaseSpec c = SampleCase(s, 2);  // an L
  const CaseResult r = RunCase(c, dir, CaseMode::kOnDisk);
  EXPECT_TRUE(r.passed) << r.reason << (r.failures.empty() ? "" : ": " + r.failures[0].detail);
  EXPECT_GT(r.figures.at("frames"), 0);
  EXPECT_EQ(r.figures.at("frames"), r.figures.at("truth_frames"));
  for (const char* stage : {"gen", "route", "sequence", "truth", "engine", "engine_run", "engine_checks", "engine_eval", "total"})
    EXPECT_GT(r.times.count(stage), 0u) << stage;
  const Json j = ToJson(r);
  EXPECT_EQ(ToJson(CaseResultFromJson(JsonReader(j, ""))).dump(), j.dump());
  fs::remove_all(dir);
}

TEST(SweepCase, TheEngineStageScoresEveryFrameAndFailsOnlyBelowAThreshold) {
  Sweep s = ExampleSweep("small.json");
  const fs::path dir = fs::temp_directory_path() / "hallway_sweep_engine_test";
  fs::remove_all(dir);
  const CaseSpec c = SampleCase(s, 3);  // a T, no threshold
  const CaseResult r = RunCase(c, dir / "free", CaseMode::kOnDisk);
  ASSERT_TRUE(r.passed) << r.reason << (r.failures.empty() ? "" : ": " + r.failures[0].detail);
  const double frames = r.figures.at("frames");
  EXPECT_GT(frames, 0);
  EXPECT_EQ(r.figures.at("engine_frames"), frames);
  EXPECT_EQ(r.figures.at("engine_scored_frames"), frames);
  const double psm_ok = r.figures.at("engine_psm_correct_frames"), wrong = r.figures.at("engine_psm_wrong_frames");
  EXPECT_EQ(psm_ok + wrong, frames);
  EXPECT_DOUBLE_EQ(r.figures.at("engine_psm_percent"), 100.0 * psm_ok / frames);
  EXPECT_DOUBLE_EQ(r.figures.at("engine_aos_percent"), 100.0 * r.figures.at("engine_aos_correct_frames") / frames);
  EXPECT_LE(r.figures.at("engine_aos_correct_psm_wrong_frames"), wrong);
  EXPECT_EQ(r.figures.count("engine_aos_psm_wrong_percent"), wrong > 0 ? 1u : 0u);
  EXPECT_GT(r.figures.at("engine_ms_per_frame"), 0.0);
  EXPECT_TRUE(fs::exists(dir / "free" / "run" / "score.json"));
  // The frames' first one has no model yet: the PSM is not right on every frame.
  ASSERT_GT(wrong, 0);
  const double p = r.figures.at("engine_psm_percent");

  // At the accuracy measured the case passes; just above it, it fails as engine/psm-accuracy.
  CaseSpec at = c, above = c;
  at.engine.min_psm_percent = p;
  above.engine.min_psm_percent = p + 0.1;
  const CaseResult r_at = RunCase(at, dir / "at", CaseMode::kOnDisk);
  const CaseResult r_above = RunCase(above, dir / "above", CaseMode::kOnDisk);
  EXPECT_TRUE(r_at.passed) << r_at.reason;
  ASSERT_FALSE(r_above.passed);
  EXPECT_EQ(r_above.reason, "engine/psm-accuracy");
  EXPECT_EQ(r_above.failure_counts.size(), 1u);
  ASSERT_FALSE(r_above.failing_frames.empty());
  EXPECT_TRUE(r_above.first_failing_frame.contains("engine")) << r_above.first_failing_frame.dump();
  EXPECT_FALSE(r_above.first_failing_frame["engine"]["psm_correct"].get<bool>());
  EXPECT_TRUE(r_above.first_failing_frame["engine"].contains("truth"));
  // Same input, same figures (the engine's time aside).
  for (const auto& [k, v] : r.figures) {
    if (k.find("_ms") == std::string::npos) {
      EXPECT_EQ(r_at.figures.at(k), v) << k;
    }
  }
  // An accuracy failure keeps its frames when shrunk: fewer frames would change what is measured.
  for (const ShrinkCandidate& k : ShrinkCandidates(above, r_above)) EXPECT_EQ(k.spec.trajectory.max_frames, above.trajectory.max_frames) << k.step;
  fs::remove_all(dir);
}

TEST(SweepCase, InMemoryAndOnDiskGiveTheSameVerdictsAndFigures) {
  // The frames straight from the renderer to the truth checks and the engine
  // (FrameStagesFor) against the same frames written, read back, run and
  // scored (StagesFor): the same verdicts and figures, the times aside, and
  // nothing on disk in memory.
  const Sweep s = ExampleSweep("small.json");
  const fs::path dir = fs::temp_directory_path() / "hallway_sweep_modes_test";
  fs::remove_all(dir);
  for (int index : {0, 2, 3}) {
    CaseSpec c = SampleCase(s, index);
    if (index == 2) c.engine.min_aos_percent = 100.0;  // an accuracy failure, with its frame figures
    const fs::path mem = dir / ("mem" + std::to_string(index)), disk = dir / ("disk" + std::to_string(index));
    const CaseResult m = RunCase(c, mem, CaseMode::kInMemory);
    const CaseResult d = RunCase(c, disk, CaseMode::kOnDisk);
    EXPECT_EQ(m.passed, d.passed) << index;
    EXPECT_EQ(m.reason, d.reason) << index;
    EXPECT_EQ(m.failure_counts, d.failure_counts) << index;
    EXPECT_EQ(m.failing_frames, d.failing_frames) << index;
    // The pose files on disk hold 9 decimals; in memory the pose is exact.
    Json mf = m.first_failing_frame, df = d.first_failing_frame;
    for (const std::string stage : {"truth", "engine"}) {
      if (!mf.contains(stage) || !mf[stage].contains("truth")) continue;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(mf[stage]["truth"]["pose"][k].get<double>(), df[stage]["truth"]["pose"][k].get<double>(), 1e-9);
      mf[stage]["truth"].erase("pose");
      df[stage]["truth"].erase("pose");
    }
    EXPECT_EQ(mf.dump(), df.dump()) << index;
    EXPECT_EQ(m.route, d.route);
    ASSERT_GT(m.figures.count("engine_scored_frames"), 0u) << index;
    EXPECT_EQ(m.figures.size(), d.figures.size()) << index;
    // The counts exactly; the error medians to 1e-6 (on disk the engine
    // reads the poses' 9 decimals; 84 cases differed by at most 1e-7).
    for (const auto& [k, v] : d.figures) {
      if (k.find("_ms") != std::string::npos) continue;
      if (k.find("engine_median_") == 0)
        EXPECT_NEAR(m.figures.at(k), v, 1e-6 * std::max(1.0, std::abs(v))) << index << " " << k;
      else
        EXPECT_EQ(m.figures.at(k), v) << index << " " << k;
    }
    for (const char* stage : {"render", "sequence", "truth", "engine", "engine_run", "engine_checks", "engine_eval"})
      EXPECT_GT(m.times.count(stage), 0u) << stage;
    EXPECT_FALSE(fs::exists(mem / "sequence")) << "nothing written in memory";
    EXPECT_FALSE(fs::exists(mem / "run"));
    EXPECT_TRUE(fs::exists(disk / "sequence" / "manifest.json"));
    if (index == 2) {
      EXPECT_EQ(m.reason, "engine/aos-accuracy");
      EXPECT_TRUE(m.first_failing_frame["engine"].contains("truth")) << m.first_failing_frame.dump();
    }
  }
  fs::remove_all(dir);
}

TEST(SweepSpec, TheEngineSectionIsReadWrittenAndChecked) {
  const std::string head = R"({"schema": "hallway.sweep/1", "name": "x", "base_seed": 1, "cases": 3, "families": [{"name": "a", "layout": "L"}])";
  auto read = [&](const std::string& engine) { return SweepFromJson(JsonReader(Json::parse(head + engine + "}"), "")); };
  EXPECT_TRUE(read("").engine.run);  // on by default
  EXPECT_FALSE(read(R"(, "engine": {"run": false})").engine.run);
  const Sweep s = read(R"(, "engine": {"min_psm_percent": 25, "options": {"filter": {}}})");
  EXPECT_EQ(s.engine.min_psm_percent, 25.0);
  EXPECT_FALSE(s.engine.min_aos_percent);
  const CaseSpec c = SampleCase(s, 1);
  EXPECT_EQ(c.engine, s.engine);
  const Json j = ToJson(c);
  EXPECT_EQ(CaseSpecFromJson(JsonReader(j, "")).engine, s.engine);
  Json old = j;
  old.erase("engine");  // a case file from before the engine stage
  EXPECT_EQ(CaseSpecFromJson(JsonReader(old, "")).engine, EngineStageOptions{});
  for (const char* bad : {R"(, "engine": {"min_psm_percent": 120})", R"(, "engine": {"run": false, "min_aos_percent": 10})",
                          R"(, "engine": {"rn": true})", R"(, "engine": {"options": {"filtre": {}}})"})
    EXPECT_THROW(read(bad), InputError) << bad;
}

TEST(SweepCase, TheInjectedCheckFailsOnLargeWorldsOnly) {
  Sweep s = ExampleSweep("small.json");
  s.testing.fail_above_nodes = 3;
  const fs::path dir = fs::temp_directory_path() / "hallway_sweep_inject_test";
  s.engine.run = false;  // the truth-only pipeline
  const CaseSpec a = SampleCase(s, 0), b = SampleCase(s, 4);
  const CaseResult corridor = RunCase(a, dir / "a", CaseMode::kOnDisk);
  const CaseResult plus = RunCase(b, dir / "b", CaseMode::kOnDisk);
  EXPECT_EQ(corridor.times.count("engine"), 0u);
  EXPECT_EQ(corridor.figures.count("engine_frames"), 0u);
  EXPECT_TRUE(corridor.passed) << corridor.reason;
  EXPECT_FALSE(plus.passed);
  EXPECT_EQ(plus.reason, "inject/nodes");
  EXPECT_EQ(plus.failure_counts.at("inject/nodes"), 1);
  fs::remove_all(dir);
}

TEST(SweepShrink, CandidatesAreValidAndSmaller) {
  const Sweep s = ExampleSweep("rare-layouts.json");
  for (int i : {7, 8, 17, 18}) {  // networks
    CaseSpec c = SampleCase(s, i);
    CaseResult failure;
    AddFailure(failure, {"truth", "found-twice", 5, ""});
    const auto cands = ShrinkCandidates(c, failure);
    ASSERT_FALSE(cands.empty());
    bool removes = false;
    for (const ShrinkCandidate& k : cands) {
      EXPECT_NO_THROW((void)ComputeLayoutGeometry(k.spec.world)) << k.step;
      EXPECT_LE(k.spec.world.graph.nodes.size(), c.world.graph.nodes.size()) << k.step;
      EXPECT_LE(k.spec.trajectory.max_frames, c.trajectory.max_frames) << k.step;
      removes = removes || k.spec.world.graph.nodes.size() < c.world.graph.nodes.size();
    }
    EXPECT_TRUE(removes) << i;
    EXPECT_EQ(cands.front().spec.trajectory.max_frames, 6);  // up to the first failing frame
  }
}

TEST(SweepRun, ShardsAndCaseNames) {
  EXPECT_EQ(ParseShard("2/4"), std::make_pair(2, 4));
  EXPECT_THROW(ParseShard("4/4"), InputError);
  EXPECT_THROW(ParseShard("1"), InputError);
  EXPECT_THROW(ParseShard("1/2x"), InputError);
  EXPECT_EQ(CaseName(42), "c0000042");
}

TEST(SweepSummary, DependsOnTheSetOfResultsNotTheirOrder) {
  std::vector<CaseResult> a;
  for (int i = 0; i < 6; ++i) {
    CaseResult r;
    r.index = i;
    r.family = i % 2 ? "odd" : "even";
    r.params["width"] = 1.0 + i;
    r.bins["width"] = i % 4;
    if (i % 3 == 0) AddFailure(r, {"truth", "found-twice", i, "x"});
    if (i != 5) {  // case 5 ran no engine
      r.figures["engine_frames"] = r.figures["engine_scored_frames"] = 4 + i;
      r.figures["engine_psm_correct_frames"] = i;
      r.figures["engine_psm_wrong_frames"] = 4;
      r.figures["engine_aos_correct_frames"] = 2 + i;
      r.figures["engine_aos_correct_psm_wrong_frames"] = i % 2 ? 1 : 0;
    }
    a.push_back(r);
  }
  const Json s = Summarize(a, {}, {.timing = false});
  EXPECT_EQ(s["cases"], 6);
  EXPECT_EQ(s["passed"], 4);
  EXPECT_EQ(s["failures"]["truth/found-twice"]["count"], 2);
  EXPECT_EQ(s["families"]["even"]["passed"], 2);  // 0 failed; 2, 4 passed
  EXPECT_EQ(s["bins"]["odd"]["width"][0]["values"], Json::array({2.0, 6.0}));  // cases 1 and 5 in bin 1
  EXPECT_FALSE(s.contains("timing"));
  // The engine's figures pooled over frames: cases 0-4, 4+5+6+7+8 = 30 frames.
  EXPECT_EQ(s["engine"]["cases"], 5);
  EXPECT_EQ(s["engine"]["frames"], 30);
  EXPECT_DOUBLE_EQ(s["engine"]["psm_percent"].get<double>(), 100.0 * (0 + 1 + 2 + 3 + 4) / 30);
  EXPECT_DOUBLE_EQ(s["engine"]["aos_percent"].get<double>(), 100.0 * (2 + 3 + 4 + 5 + 6) / 30);
  EXPECT_DOUBLE_EQ(s["engine"]["aos_psm_wrong_percent"].get<double>(), 100.0 * 2 / 20);
  EXPECT_EQ(s["families"]["odd"]["engine"]["frames"], 5 + 7);  // cases 1, 3
  EXPECT_EQ(s["bins"]["odd"]["width"][0]["engine"]["frames"], 5);  // case 1 (case 5 ran no engine)
  std::vector<CaseResult> reversed(a.rbegin(), a.rend());
  EXPECT_EQ(Summarize(reversed, {}, {.timing = false}).dump(), s.dump());
  EXPECT_FALSE(SummaryTable(s).empty());
}

}  // namespace
}  // namespace hallway::sweep
