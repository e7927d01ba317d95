#pragma once
// Running the engine over a sequence on disk and scoring the run, shared by
// `hallway run`, `hallway eval` and `hallway demo`.
//
// The run reads what a robot has and nothing more: camera.json (the
// intrinsics), the poses (groundtruth.txt / pose.txt) and rgb/ images. It
// never opens depth/, labels/, truth/, world.json or the manifest's world.

#include <filesystem>
#include <optional>
#include <string>

#include "engine/estimator/engine_options.h"
#include "engine/estimator/psm_estimator.h"
#include "sim/score.h"

namespace hallway::tools {

struct RunRequest {
  EngineOptions engine;
  int max_frames = 0;  // 0: every frame
  bool progress = true;
  // OpenCV's threads (0: its default); the output is the same for any count.
  int threads = 0;
  // A camera.json to use instead of the sequence's (dataset folders).
  std::optional<std::filesystem::path> camera;
};

struct RunSummary {
  int frames = 0;
  double seconds = 0.0;           // wall clock of the whole run, decoding included
  double engine_ms_per_frame = 0;  // Step() alone (image decode excluded)
  StageTimes mean_times;
  int max_hypotheses = 0;
  std::string OneLine() const;
};

// Writes RUN/NNNNNN.json (hallway.estimate/1) and RUN/summary.json.
RunSummary RunEngine(const std::filesystem::path& sequence, const std::filesystem::path& run, const RunRequest& request);

struct EvalSummary {
  int frames = 0;
  double psm_correct = 0.0;                // fraction of frames
  double aos_correct = 0.0;
  double aos_correct_when_psm_wrong = 0.0;  // among frames with a wrong PSM (NaN when none)
  int psm_wrong_frames = 0;
  double median_angle_error = 0.0;     // rad
  double median_offset_error = 0.0;    // m
  double median_endpoint_error = 0.0;  // m
  // Among frames with truth walls in view whose estimate holds its
  // hypothesis set: the fraction whose set holds every truth wall
  // (CoverTruthWalls; NaN when no frame does), and the fraction of truth
  // walls it holds.
  int hypothesis_set_frames = 0;
  double hypothesis_set_complete = 0.0;
  double hypothesis_set_walls = 0.0;
  // "PSM 91.2%  AOS 95.0%  AOS|PSM wrong 80.0% (seed: 92.18%, 73.72%)  angle 0.8 deg  offset 0.04 m  endpoint 0.10 m
  //  (300 frames)  hypothesis set holds the truth 97.0%"
  std::string OneLine() const;
};

// Scores RUN against SEQ's truth and writes RUN/score.json (or `out`).
EvalSummary EvaluateRun(const std::filesystem::path& sequence, const std::filesystem::path& run,
                        const std::optional<std::filesystem::path>& out = std::nullopt, const ScoreOptions& options = {});

// Pools several evaluations (frame-weighted) for an overall line.
EvalSummary Pool(const std::vector<EvalSummary>& parts);

}  // namespace hallway::tools
