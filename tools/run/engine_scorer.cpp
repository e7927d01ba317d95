#include "tools/run/engine_scorer.h"

#include <chrono>

namespace hallway::tools {

EngineFrame RobotView(const SimFrame& frame, const PinholeIntrinsics& K) {
  EngineFrame e;
  e.index = frame.index;
  e.t = frame.t;
  e.image = frame.image.rgb;
  e.K = K;
  e.T_world_camera = frame.T_world_camera;
  e.T_world_robot = frame.T_world_robot;
  return e;
}

EngineScorer::EngineScorer(const EngineOptions& options, const PinholeIntrinsics& K, const ScoreOptions& score, FrameHook on_frame)
    : estimator_(options), K_(K), on_frame_(std::move(on_frame)), pool_(score) {}

Estimate EngineScorer::Step(const EngineFrame& frame) {
  const auto t0 = std::chrono::steady_clock::now();
  Estimate e = estimator_.Step(frame);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  tally_.Add(e, ms);
  engine_seconds_ += ms / 1000.0;
  return e;
}

void EngineScorer::Consume(const SimFrame& frame) {
  const Estimate e = Step(RobotView(frame, K_));
  const FrameScore& score = pool_.Add(frame.index, e.psm, e.aos, frame.truth, &e.hypothesis_set);
  if (on_frame_) on_frame_(frame, e, score);
}

}  // namespace hallway::tools
