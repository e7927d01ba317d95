#pragma once
// The engine as a consumer of a simulated drive (sim/frame_source.h),
// scored in memory: what `hallway run` + `hallway eval` do through a
// sequence folder, with no folder.
//
// Each frame is split in two at RobotView: the engine gets an EngineFrame
// (the rgb image, the intrinsics, the camera and robot poses: what a robot
// has) and nothing else; the frame's truth goes only to the scorer
// (ScorePool), which compares the estimate with it. Depth, labels and truth
// never reach PsmEstimator: EngineScorer::Step, the one call into the
// engine, takes an EngineFrame.
//
//   FrameSource source(world, request, renderer);
//   EngineScorer engine(options, request.rig.intrinsics);
//   DriveFrames(source, {&engine});
//   engine.eval().OneLine();

#include <functional>

#include "engine/estimator/engine_options.h"
#include "engine/estimator/psm_estimator.h"
#include "sim/frame_source.h"
#include "tools/run/run_tally.h"

namespace hallway::tools {

// The engine's view of a simulated frame: image, K and poses only.
EngineFrame RobotView(const SimFrame& frame, const PinholeIntrinsics& K);

class EngineScorer final : public FrameConsumer {
 public:
  // Called after each frame with the frame, its estimate and its score.
  using FrameHook = std::function<void(const SimFrame&, const Estimate&, const FrameScore&)>;

  // Throws InputError for invalid engine options.
  EngineScorer(const EngineOptions& options, const PinholeIntrinsics& K, const ScoreOptions& score = {}, FrameHook on_frame = {});
  void Consume(const SimFrame& frame) override;

  // The engine's figures (RunSummary::seconds: the engine's own time) and
  // the scores so far, computed as RunEngine and EvaluateRun compute them.
  RunSummary run() const { return tally_.Summary(engine_seconds_); }
  EvalSummary eval() const { return pool_.Summary(); }
  const ScorePool& scores() const { return pool_; }

 private:
  Estimate Step(const EngineFrame& frame);

  PsmEstimator estimator_;
  PinholeIntrinsics K_;
  FrameHook on_frame_;
  RunTally tally_;
  ScorePool pool_;
  double engine_seconds_ = 0.0;
};

}  // namespace hallway::tools
