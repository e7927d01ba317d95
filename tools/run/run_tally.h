#pragma once
// Per-frame tallies of an engine run, shared by the run over a sequence on
// disk (RunEngine, EvaluateRun: tools/run/engine_run.h) and the engine fed
// in memory (EngineScorer: tools/run/engine_scorer.h), so both give their
// figures by the same arithmetic.
//   RunTally   the engine's side: Step() times, stage times, the largest filter;
//   ScorePool  the scorer's side: each frame's estimate scored against its
//              truth, pooled into an EvalSummary.

#include <vector>

#include "engine/estimator/psm_estimator.h"
#include "sim/frame_truth.h"
#include "sim/score.h"
#include "tools/run/engine_run.h"

namespace hallway::tools {

class RunTally {
 public:
  // One frame's estimate and the milliseconds its Step() took.
  void Add(const Estimate& estimate, double step_ms);
  // The frames so far; `seconds` is the caller's wall clock of the run.
  RunSummary Summary(double seconds) const;

 private:
  int frames_ = 0;
  double engine_ms_ = 0.0;
  StageTimes sum_;
  int max_hypotheses_ = 0;
};

class ScorePool {
 public:
  explicit ScorePool(ScoreOptions options = {}) : options_(std::move(options)) {}
  // Scores frame `frame`'s estimate against its truth, adds it, and returns
  // its score; with the estimate's hypothesis set, also whether the set
  // holds the truth's walls (CoverTruthWalls).
  const FrameScore& Add(int frame, const Psm& psm, const Aos& aos, const FrameTruth& truth, const Psm* hypothesis_set = nullptr);
  const std::vector<FrameScore>& scores() const { return scores_; }
  // The headline over the frames added (NaN fractions when none).
  EvalSummary Summary() const;
  // score.json's document (sim/score.h ToJson) with the headline.
  Json ScoreJson() const;

 private:
  ScoreOptions options_;
  std::vector<FrameScore> scores_;
  std::vector<Coverage> coverage_;  // of the frames with a hypothesis set and truth walls in view
};

}  // namespace hallway::tools
