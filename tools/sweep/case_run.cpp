#include "tools/sweep/case_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <thread>

#include "engine/core/error.h"
#include "engine/model/model_json.h"
#include "sim/route.h"
#include "sim/sequence_reader.h"
#include "sim/sequence_writer.h"
#include "sim/trajectory.h"
#include "tests/testing/invariants.h"
#include "tools/sweep/engine_stage.h"
#include "worlds/generate.h"

namespace hallway::sweep {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Json FailureJson(const Failure& f) {
  return {{"stage", f.stage}, {"rule", f.rule}, {"frame", f.frame}, {"detail", f.detail}};
}

}  // namespace

Json TruthFigures(const FrameTruth& truth, const Pose2& pose) {
  int segments = 0;
  for (const Wall& w : truth.psm.walls) segments += static_cast<int>(w.segments.size());
  std::map<std::string, int> types;
  for (const Opportunity& o : truth.aos.opportunities) ++types[ToString(o.type)];
  return {{"pose", {pose.x, pose.y, pose.theta}},
          {"walls", truth.psm.walls.size()},
          {"segments", segments},
          {"opportunities", truth.aos.opportunities.size()},
          {"paths", truth.aos.paths},
          {"at_place", truth.aos.AtPlace()},
          {"types", types}};
}

// The truth checks of each frame, and the stage's figures, whichever way
// the frames come.
class TruthTally {
 public:
  void Missing(int i) {
    ++frames_;
    out_.failures.push_back({"truth", "missing", i, "truth of frame " + std::to_string(i) + " missing"});
  }
  void Add(int i, const FrameTruth& truth, const Pose2& pose) {
    ++frames_;
    std::vector<testing::Violation> found = testing::PsmViolations(truth.psm);
    // The star's invariants assume a valid model (ExtractAos's precondition).
    if (found.empty()) found = testing::AosInvariantViolations(truth.psm, pose, truth.aos);
    for (testing::Violation& v : found) out_.failures.push_back({"truth", v.rule, i, std::move(v.detail)});
    if (!found.empty() && out_.frame_figures.size() < 4) out_.frame_figures[i] = TruthFigures(truth, pose);
    walls_last_ = static_cast<int>(truth.psm.walls.size());
    opportunities_ += static_cast<int>(truth.aos.opportunities.size());
  }
  StageOutcome Finish() {
    out_.figures["truth_frames"] = frames_;
    out_.figures["observed_walls"] = walls_last_;
    out_.figures["mean_opportunities"] = frames_ > 0 ? static_cast<double>(opportunities_) / frames_ : 0.0;
    return std::move(out_);
  }

 private:
  StageOutcome out_;
  int frames_ = 0, walls_last_ = 0, opportunities_ = 0;
};

TruthFrameChecks::TruthFrameChecks() : tally_(std::make_unique<TruthTally>()) {}
TruthFrameChecks::~TruthFrameChecks() = default;
void TruthFrameChecks::Consume(const SimFrame& f) { tally_->Add(f.index, f.truth, f.T_world_robot); }
StageOutcome TruthFrameChecks::Finish() { return tally_->Finish(); }

StageOutcome TruthChecks::Run(const std::filesystem::path& sequence_dir, const World& /*world*/) const {
  const SequenceReader reader = SequenceReader::Open(sequence_dir);
  TruthTally tally;
  for (int i = 0; i < reader.size(); ++i) {
    if (const std::optional<FrameTruth> truth = reader.ReadTruth(i))
      tally.Add(i, *truth, reader.RobotPose(i));
    else
      tally.Missing(i);
  }
  return tally.Finish();
}

std::vector<std::unique_ptr<SequenceStage>> StagesFor(const CaseSpec& c) {
  std::vector<std::unique_ptr<SequenceStage>> stages;
  stages.push_back(std::make_unique<TruthChecks>());
  if (c.engine.run) stages.push_back(std::make_unique<EngineStage>(c.engine));
  return stages;
}

std::vector<std::unique_ptr<FrameStage>> FrameStagesFor(const CaseSpec& c) {
  std::vector<std::unique_ptr<FrameStage>> stages;
  stages.push_back(std::make_unique<TruthFrameChecks>());
  if (c.engine.run) stages.push_back(std::make_unique<EngineFrameStage>(c.engine, c.Request().rig.intrinsics));
  return stages;
}

void AddFailure(CaseResult& result, Failure failure) {
  if (result.passed) result.reason = failure.reason();
  result.passed = false;
  ++result.failure_counts[failure.reason()];
  if (failure.frame >= 0 && !std::binary_search(result.failing_frames.begin(), result.failing_frames.end(), failure.frame))
    result.failing_frames.insert(std::lower_bound(result.failing_frames.begin(), result.failing_frames.end(), failure.frame), failure.frame);
  if (result.failures.size() < kMaxFailureDetails) result.failures.push_back(std::move(failure));
}

Json ToJson(const CaseResult& r) {
  Json failures = Json::array();
  for (const Failure& f : r.failures) failures.push_back(FailureJson(f));
  return {{"schema", kResultSchema},
          {"case", r.index},
          {"family", r.family},
          {"params", r.params},
          {"bins", r.bins},
          {"verdict", r.passed ? "pass" : "fail"},
          {"reason", r.reason},
          {"failures", failures},
          {"failure_counts", r.failure_counts},
          {"failing_frames", r.failing_frames},
          {"first_failing_frame", r.first_failing_frame},
          {"figures", r.figures},
          {"times", r.times},
          {"route", r.route}};
}

CaseResult CaseResultFromJson(const JsonReader& j) {
  j.ExpectSchema(kResultSchema);
  CaseResult r;
  r.index = j.At("case").Int32();
  r.family = j.At("family").String();
  for (const auto& [k, v] : j.At("params").value().items()) r.params[k] = j.At("params").At(k).Number();
  for (const auto& [k, v] : j.At("bins").value().items()) r.bins[k] = j.At("bins").At(k).Int32();
  const std::string verdict = j.At("verdict").String();
  if (verdict != "pass" && verdict != "fail") j.At("verdict").Fail("must be pass or fail");
  r.passed = verdict == "pass";
  r.reason = j.At("reason").String();
  const JsonReader fs = j.At("failures");
  for (std::size_t i = 0; i < fs.ArraySize(); ++i) {
    const JsonReader f = fs.At(i);
    r.failures.push_back({f.At("stage").String(), f.At("rule").String(), f.At("frame").Int32(), f.At("detail").String()});
  }
  for (const auto& [k, v] : j.At("failure_counts").value().items()) r.failure_counts[k] = j.At("failure_counts").At(k).Int32();
  const JsonReader ff = j.At("failing_frames");
  for (std::size_t i = 0; i < ff.ArraySize(); ++i) r.failing_frames.push_back(ff.At(i).Int32());
  r.first_failing_frame = j.At("first_failing_frame").value();
  for (const auto& [k, v] : j.At("figures").value().items()) r.figures[k] = j.At("figures").At(k).Number();
  for (const auto& [k, v] : j.At("times").value().items()) r.times[k] = j.At("times").At(k).Number();
  r.route = j.At("route").String();
  return r;
}

CaseResult RunCase(const CaseSpec& c, const std::filesystem::path& out_dir, CaseMode mode) {
  const auto t_case = Clock::now();
  CaseResult result;
  result.index = c.index;
  result.family = c.family;
  result.params = c.params;
  result.bins = c.bins;
  if (c.testing.crash) std::abort();
  if (c.testing.hang)
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  const auto finish = [&]() -> CaseResult {
    result.times["total"] = Since(t_case);
    return result;
  };
  try {
    // gen
    auto t0 = Clock::now();
    World world;
    try {
      world = GenerateWorld(c.world);
    } catch (const InputError& e) {
      AddFailure(result, {"gen", "invalid", -1, e.what()});
      return finish();
    }
    result.times["gen"] = Since(t0);
    for (const auto& [k, v] : WorldFigures(c.world)) result.figures[k] = v;
    result.figures["walls"] = static_cast<double>(world.truth.walls.size());
    for (testing::Violation& v : testing::PsmViolations(world.truth)) AddFailure(result, {"world", v.rule, -1, v.detail});
    if (c.testing.fail_above_nodes > 0 && static_cast<int>(c.world.graph.nodes.size()) > c.testing.fail_above_nodes)
      AddFailure(result, {"inject", "nodes", -1,
                          "injected check: " + std::to_string(c.world.graph.nodes.size()) + " nodes > " + std::to_string(c.testing.fail_above_nodes)});

    // route
    t0 = Clock::now();
    SequenceRequest request = c.Request();
    request.replace = true;  // the case's scratch sequence, left by an earlier try of the same case
    try {
      const Route route = RouteFromText(request.route, world.spec.graph, request.seed, "route");
      result.route = route.ToString();
      const Trajectory trajectory = PlanTrajectory(world.spec.graph, route, request.trajectory);
      result.figures["route_nodes"] = static_cast<double>(route.nodes.size());
      result.figures["route_frames"] = static_cast<double>(trajectory.frames().size());
      if (const auto v = FindFreeSpaceViolation(trajectory, world.free_space, route, request.trajectory.margin)) {
        const int frame = static_cast<int>(std::floor(v->t * request.trajectory.fps));
        AddFailure(result, {"route", v->inside ? "margin" : "outside", frame < static_cast<int>(trajectory.frames().size()) ? frame : -1, v->message});
        result.times["route"] = Since(t0);
        return finish();
      }
    } catch (const NoRouteError& e) {
      AddFailure(result, {"route", "no-route", -1, e.what()});
      return finish();
    } catch (const InputError& e) {
      AddFailure(result, {"route", "invalid", -1, e.what()});
      return finish();
    }
    result.times["route"] = Since(t0);

    std::map<int, Json> frame_figures;
    const auto add_outcome = [&](const std::string& stage, StageOutcome o) {
      for (const auto& [k, v] : o.times) result.times[k] = v;
      for (const auto& [k, v] : o.figures) result.figures[k] = v;
      for (Failure& f : o.failures) AddFailure(result, std::move(f));
      for (auto& [frame, figures] : o.frame_figures) frame_figures[frame][stage] = std::move(figures);
    };
    if (mode == CaseMode::kInMemory) {
      // the drive, each frame to every stage as it is rendered
      t0 = Clock::now();
      const std::vector<std::unique_ptr<FrameStage>> stages = FrameStagesFor(c);
      std::vector<FrameConsumer*> consumers;
      for (const auto& stage : stages) consumers.push_back(stage.get());
      std::vector<double> stage_seconds;
      try {
        std::unique_ptr<Renderer> renderer = MakeRenderer(request.backend, world, request.render);
        FrameSource source(world, request, *renderer);
        stage_seconds = DriveFrames(source, consumers);
        result.figures["frames"] = source.size();
        result.times["render"] = source.seconds_render();
        result.times["truth_track"] = source.seconds_truth();
        result.times["sequence"] = source.seconds_render() + source.seconds_truth();
      } catch (const InputError& e) {
        AddFailure(result, {"sequence", "error", -1, e.what()});
        return finish();
      }
      for (std::size_t k = 0; k < stages.size(); ++k) {
        const auto s0 = Clock::now();
        StageOutcome o = stages[k]->Finish();
        result.times[stages[k]->name()] = stage_seconds[k] + Since(s0);
        add_outcome(stages[k]->name(), std::move(o));
      }
      result.times["drive"] = Since(t0);
    } else {
      // sequence
      t0 = Clock::now();
      const std::filesystem::path seq = out_dir / "sequence";
      try {
        const SequenceSummary s = WriteSequence(world, request, seq);
        result.figures["frames"] = s.frames;
        result.times["render"] = s.seconds_render;
        result.times["truth_track"] = s.seconds_truth;
        result.times["encode"] = s.seconds_encode;
      } catch (const InputError& e) {
        AddFailure(result, {"sequence", "error", -1, e.what()});
        return finish();
      }
      result.times["sequence"] = Since(t0);

      // the stages on the written folder
      for (const auto& stage : StagesFor(c)) {
        t0 = Clock::now();
        StageOutcome o = stage->Run(seq, world);
        result.times[stage->name()] = Since(t0);
        add_outcome(stage->name(), std::move(o));
      }
    }
    if (!frame_figures.empty()) {
      result.first_failing_frame = frame_figures.begin()->second;
      result.first_failing_frame["frame"] = frame_figures.begin()->first;
    }
  } catch (const std::exception& e) {
    AddFailure(result, {"error", "exception", -1, e.what()});
  }
  return finish();
}

}  // namespace hallway::sweep
