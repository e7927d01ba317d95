#pragma once
// The engine stage of a sweep case, in two forms with one verdict:
//   EngineStage       on the written sequence: RunEngine (images and poses
//                     only, into the case's run/ folder beside sequence/),
//                     then EvaluateRun against the sequence's truth;
//   EngineFrameStage  fed in memory as the frames are rendered: EngineScorer
//                     (tools/run/engine_scorer.h; the engine gets RobotView,
//                     image, K and poses, and the scorer the truth).
// In both, every estimate is checked against the model invariants and the
// run is scored against the truth.
//
// What fails a case here (docs/sweep.md, "What an engine failure is"):
//   engine/error            the run or the scoring threw (the engine's Step
//                           never throws for bad data, so this is a bug)
//   engine/<psm rule>       an estimate's PSM is not a valid model
//   engine/<aos rule>       an estimate's star breaks an AOS invariant under
//                           its own PSM at the frame's robot pose
//   engine/psm-accuracy     fewer frames with a correct PSM than the sweep
//   engine/aos-accuracy     file's min_psm_percent / min_aos_percent (only
//                           when set; a low accuracy alone is a figure)
// Figures (results.jsonl): engine_frames, the counts and percentages of
// frames with a correct PSM, a correct AOS and a correct AOS among the
// frames with a wrong PSM, the median errors, the engine's milliseconds a
// frame and per engine stage. Times: engine_run, engine_checks, engine_eval.

#include "tools/sweep/case_run.h"
#include "tools/sweep/sweep_spec.h"

#include <memory>

namespace hallway::sweep {

class EngineStage final : public SequenceStage {
 public:
  explicit EngineStage(EngineStageOptions options) : options_(std::move(options)) {}
  std::string name() const override { return "engine"; }
  StageOutcome Run(const std::filesystem::path& sequence_dir, const World& world) const override;

 private:
  EngineStageOptions options_;
};

class EngineFrameStage final : public FrameStage {
 public:
  // K: the intrinsics of the case's camera (what camera.json would hold).
  // Sets OpenCV to one thread, as EngineStage does: a sweep runs its cases
  // in parallel.
  EngineFrameStage(EngineStageOptions options, const PinholeIntrinsics& K);
  ~EngineFrameStage() override;
  std::string name() const override { return "engine"; }
  void Consume(const SimFrame& frame) override;
  StageOutcome Finish() override;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hallway::sweep
