#include "tools/sweep/engine_stage.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

#include <opencv2/core.hpp>

#include "engine/core/error.h"
#include "engine/estimator/estimate_json.h"
#include "sim/sequence_format.h"
#include "sim/sequence_reader.h"
#include "tests/testing/invariants.h"
#include "tools/run/engine_run.h"
#include "tools/run/engine_scorer.h"

namespace hallway::sweep {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// At most this many frames get their figures kept per case.
constexpr std::size_t kFramesWithFigures = 4;

std::string Percent(double p) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f%%", p);
  return b;
}

// The figures of frame i for people reading a failure: what the engine
// estimated (a run's summary.json per_frame line and score.json frame)
// beside the truth (`truth`: TruthFigures, or null).
Json FrameFigures(const Json& run_frame, const Json& score_frame, Json truth) {
  Json j = {{"estimate",
             {{"state", run_frame.value("state", "")},
              {"walls", run_frame.value("walls", 0)},
              {"opportunities", run_frame.value("opportunities", 0)},
              {"alternatives", run_frame.value("slots", 0)}}}};
  if (!score_frame.is_null()) {
    j["psm_correct"] = score_frame.at("psm").at("correct");
    j["psm_reasons"] = score_frame.at("psm").at("reasons");
    j["aos_correct"] = score_frame.at("aos").at("correct");
    j["aos_reasons"] = score_frame.at("aos").at("reasons");
  }
  if (!truth.is_null()) j["truth"] = std::move(truth);
  return j;
}

// Adds frame i's invariant violations as failures; notes the frame when any.
void RecordViolations(int i, std::vector<testing::Violation> found, StageOutcome& out, std::vector<int>& invalid_frames) {
  for (testing::Violation& v : found) out.failures.push_back({"engine", v.rule, i, std::move(v.detail)});
  if (!found.empty()) invalid_frames.push_back(i);
}

// What both forms of the stage conclude from a run: the figures, the
// accuracy thresholds, and the figures of the first failing frames.
// per_frame: summary.json's "per_frame" lines; scored: score.json's "frames".
void Conclude(const EngineStageOptions& options, const tools::RunSummary& run, const tools::EvalSummary& eval, const Json& per_frame,
              const Json& scored, const std::vector<int>& invalid_frames, const std::function<Json(int)>& truth_figures, StageOutcome& out) {
  out.figures["engine_frames"] = run.frames;
  out.figures["engine_ms_per_frame"] = run.engine_ms_per_frame;
  out.figures["engine_tracking_ms"] = run.mean_times.tracking_ms;
  out.figures["engine_lines_ms"] = run.mean_times.lines_ms;
  out.figures["engine_boundaries_ms"] = run.mean_times.boundaries_ms;
  out.figures["engine_filter_ms"] = run.mean_times.filter_ms;
  out.figures["engine_aos_ms"] = run.mean_times.aos_ms;
  out.figures["engine_max_alternatives"] = run.max_hypotheses;

  const int frames = eval.frames;
  const int psm_ok = static_cast<int>(std::lround(eval.psm_correct * frames));
  const int aos_ok = static_cast<int>(std::lround(eval.aos_correct * frames));
  const int psm_wrong = eval.psm_wrong_frames;
  const int aos_ok_psm_wrong = psm_wrong > 0 ? static_cast<int>(std::lround(eval.aos_correct_when_psm_wrong * psm_wrong)) : 0;
  out.figures["engine_scored_frames"] = frames;
  out.figures["engine_psm_correct_frames"] = psm_ok;
  out.figures["engine_aos_correct_frames"] = aos_ok;
  out.figures["engine_psm_wrong_frames"] = psm_wrong;
  out.figures["engine_aos_correct_psm_wrong_frames"] = aos_ok_psm_wrong;
  out.figures["engine_psm_percent"] = 100.0 * eval.psm_correct;
  out.figures["engine_aos_percent"] = 100.0 * eval.aos_correct;
  if (psm_wrong > 0) out.figures["engine_aos_psm_wrong_percent"] = 100.0 * eval.aos_correct_when_psm_wrong;
  if (std::isfinite(eval.median_angle_error)) out.figures["engine_median_angle_deg"] = eval.median_angle_error * 180.0 / 3.14159265358979323846;
  if (std::isfinite(eval.median_offset_error)) out.figures["engine_median_offset_m"] = eval.median_offset_error;
  if (std::isfinite(eval.median_endpoint_error)) out.figures["engine_median_endpoint_m"] = eval.median_endpoint_error;

  // accuracy below the sweep's thresholds
  auto first_wrong = [&](const char* model) {
    for (const Json& f : scored)
      if (!f.at(model).at("correct").get<bool>()) return f.at("frame").get<int>();
    return -1;
  };
  std::vector<int> figure_frames = invalid_frames;
  auto threshold = [&](const std::optional<double>& min, const char* model, const char* rule, const char* what, int ok) {
    const double p = frames > 0 ? 100.0 * ok / frames : 0.0;
    if (!min || p >= *min) return;
    const int frame = first_wrong(model);
    out.failures.push_back({"engine", rule, frame,
                            std::string(what) + " correct on " + Percent(p) + " of the frames (" + std::to_string(ok) + "/" + std::to_string(frames) +
                                "), below the sweep's " + Percent(*min)});
    if (frame >= 0) figure_frames.push_back(frame);
  };
  threshold(options.min_psm_percent, "psm", "psm-accuracy", "PSM", psm_ok);
  threshold(options.min_aos_percent, "aos", "aos-accuracy", "AOS", aos_ok);
  for (int i : figure_frames) {
    if (out.frame_figures.size() >= kFramesWithFigures) break;
    if (out.frame_figures.count(i)) continue;
    const Json none;
    const Json& rf = i < static_cast<int>(per_frame.size()) ? per_frame.at(static_cast<std::size_t>(i)) : none;
    const Json& sf = i < static_cast<int>(scored.size()) ? scored.at(static_cast<std::size_t>(i)) : none;
    out.frame_figures[i] = FrameFigures(rf, sf, truth_figures(i));
  }
}

}  // namespace

StageOutcome EngineStage::Run(const std::filesystem::path& sequence_dir, const World& /*world*/) const {
  StageOutcome out;
  const std::filesystem::path run_dir = sequence_dir.parent_path() / "run";
  try {
    // run
    auto t0 = Clock::now();
    tools::RunRequest request;
    request.engine = options_.engine;
    request.progress = false;
    request.threads = 1;  // a sweep runs its cases in parallel
    const tools::RunSummary run = tools::RunEngine(sequence_dir, run_dir, request);
    out.times["engine_run"] = Since(t0);

    // the model invariants of every estimate
    t0 = Clock::now();
    const SequenceReader reader = SequenceReader::Open(sequence_dir);
    const Json run_doc = ReadJsonFile(run_dir / "summary.json");
    std::vector<int> invalid_frames;
    for (int i = 0; i < run.frames; ++i) {
      std::vector<testing::Violation> found;
      try {
        const EstimateModels est = ReadEstimateFile(run_dir / (FrameStem(i) + ".json"));
        found = testing::AosInvariantViolations(est.psm, reader.RobotPose(i), est.aos, options_.engine.aos);
      } catch (const InputError& e) {
        found.push_back({"psm-invalid", e.what()});  // ReadEstimateFile validates the PSM
      }
      RecordViolations(i, std::move(found), out, invalid_frames);
    }
    out.times["engine_checks"] = Since(t0);

    // eval
    t0 = Clock::now();
    const tools::EvalSummary eval = tools::EvaluateRun(sequence_dir, run_dir);
    const Json score = ReadJsonFile(run_dir / "score.json");
    out.times["engine_eval"] = Since(t0);
    Conclude(options_, run, eval, run_doc.at("per_frame"), score.at("frames"), invalid_frames,
             [&](int i) {
               const std::optional<FrameTruth> truth = reader.ReadTruth(i);
               return truth ? TruthFigures(*truth, reader.RobotPose(i)) : Json();
             },
             out);
  } catch (const std::exception& e) {
    out.failures.push_back({"engine", "error", -1, e.what()});
  }
  return out;
}

// The engine fed in memory: EngineScorer, with each estimate checked as it
// comes and the lines Conclude reads kept per frame.
class EngineFrameStage::Impl {
 public:
  // Never throws: an error (invalid engine options) is the stage's
  // engine/error failure, as in EngineStage.
  Impl(EngineStageOptions options, const PinholeIntrinsics& K) : options_(std::move(options)) {
    try {
      scorer_.emplace(options_.engine, K, ScoreOptions{}, [this](const SimFrame& f, const Estimate& e, const FrameScore&) { Check(f, e); });
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }

  void Consume(const SimFrame& frame) {
    if (error_) return;  // after an error the stage only reports it
    try {
      scorer_->Consume(frame);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }

  StageOutcome Finish() {
    if (error_) out_.failures.push_back({"engine", "error", -1, *error_});
    if (error_) return std::move(out_);
    try {
      const auto t0 = Clock::now();
      const tools::RunSummary run = scorer_->run();
      const tools::EvalSummary eval = scorer_->eval();
      const Json score = scorer_->scores().ScoreJson();
      out_.times["engine_run"] = run.seconds;
      out_.times["engine_checks"] = seconds_checks_;
      out_.times["engine_eval"] = seconds_consumed_ - run.seconds - seconds_checks_ + Since(t0);
      if (eval.frames == 0) ThrowInputError("engine", "no frame to score");
      Conclude(options_, run, eval, per_frame_, score.at("frames"), invalid_frames_,
               [&](int i) { return i < static_cast<int>(truth_figures_.size()) ? truth_figures_[static_cast<std::size_t>(i)] : Json(); }, out_);
    } catch (const std::exception& e) {
      out_.failures.push_back({"engine", "error", -1, e.what()});
    }
    return std::move(out_);
  }

  void AddConsumeSeconds(double s) { seconds_consumed_ += s; }

 private:
  // The estimate's model invariants, as EngineStage checks those it reads back.
  void Check(const SimFrame& f, const Estimate& e) {
    const auto t0 = Clock::now();
    std::vector<testing::Violation> found;
    if (const std::optional<std::string> why = ValidatePsm(e.psm))
      found.push_back({"psm-invalid", *why});
    else
      found = testing::AosInvariantViolations(e.psm, f.T_world_robot, e.aos, options_.engine.aos);
    RecordViolations(f.index, std::move(found), out_, invalid_frames_);
    per_frame_.push_back({{"frame", f.index}, {"state", ToString(e.state)}, {"walls", e.psm.walls.size()},
                          {"opportunities", e.aos.opportunities.size()}, {"slots", e.slots}});
    truth_figures_.push_back(TruthFigures(f.truth, f.T_world_robot));
    seconds_checks_ += Since(t0);
  }

  EngineStageOptions options_;
  std::optional<tools::EngineScorer> scorer_;
  StageOutcome out_;
  Json per_frame_ = Json::array();
  std::vector<Json> truth_figures_;
  std::vector<int> invalid_frames_;
  std::optional<std::string> error_;
  double seconds_checks_ = 0.0, seconds_consumed_ = 0.0;
};

EngineFrameStage::EngineFrameStage(EngineStageOptions options, const PinholeIntrinsics& K) {
  cv::setNumThreads(1);  // as RunRequest::threads = 1 in EngineStage: a sweep runs its cases in parallel
  impl_ = std::make_unique<Impl>(std::move(options), K);
}
EngineFrameStage::~EngineFrameStage() = default;

void EngineFrameStage::Consume(const SimFrame& frame) {
  const auto t0 = Clock::now();
  impl_->Consume(frame);
  impl_->AddConsumeSeconds(Since(t0));
}

StageOutcome EngineFrameStage::Finish() { return impl_->Finish(); }

}  // namespace hallway::sweep
