#include "tools/run/engine_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/estimator/estimate_json.h"
#include "engine/estimator/psm_estimator.h"

#include <opencv2/core.hpp>
#include "sim/frame_truth.h"
#include "sim/sequence_format.h"
#include "sim/sequence_reader.h"
#include "tools/run/run_tally.h"

namespace hallway::tools {
namespace {

std::string Percent(double f) {
  if (std::isnan(f)) return "  n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%5.1f%%", 100.0 * f);
  return b;
}

}  // namespace

std::string RunSummary::OneLine() const {
  char b[256];
  std::snprintf(b, sizeof b, "%d frames, engine %.1f ms a frame (%.0f fps; tracking %.1f, lines %.1f, boundaries %.1f, filter %.1f, aos %.2f ms), at most %d alternatives in the filter",
                frames, engine_ms_per_frame, engine_ms_per_frame > 0 ? 1000.0 / engine_ms_per_frame : 0.0, mean_times.tracking_ms, mean_times.lines_ms,
                mean_times.boundaries_ms, mean_times.filter_ms, mean_times.aos_ms, max_hypotheses);
  return b;
}

RunSummary RunEngine(const std::filesystem::path& sequence, const std::filesystem::path& run, const RunRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<CameraRig> camera;
  if (request.camera) {
    const Json doc = ReadJsonFile(*request.camera);
    camera = WithFileContext(*request.camera, [&] { return CameraRigFromJson(JsonReader(doc, "")); });
  }
  const SequenceReader reader = SequenceReader::Open(sequence, camera);
  const PinholeIntrinsics K = reader.rig().intrinsics;
  const CameraMount mount = reader.rig().mount;
  CreateDirectories(run);
  const int n = request.max_frames > 0 ? std::min(request.max_frames, reader.size()) : reader.size();
  if (request.threads > 0) cv::setNumThreads(request.threads);
  PsmEstimator estimator(request.engine);
  RunTally tally;
  Json frames = Json::array();
  int next_report = 1;
  for (int i = 0; i < n; ++i) {
    EngineFrame frame;
    frame.index = i;
    frame.t = reader.Time(i);
    frame.K = K;
    frame.T_world_camera = reader.CameraPose(i);
    frame.T_world_robot = reader.is_hallway_format() ? reader.RobotPose(i) : RobotPoseFromCamera(frame.T_world_camera, mount);
    frame.image = reader.ReadRgb(i);
    const auto s0 = std::chrono::steady_clock::now();
    const Estimate e = estimator.Step(frame);
    tally.Add(e, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count());
    WriteJsonFile(run / (FrameStem(i) + ".json"), ToJson(e));
    frames.push_back({{"frame", i}, {"state", ToString(e.state)}, {"walls", e.psm.walls.size()}, {"opportunities", e.aos.opportunities.size()},
                      {"slots", e.slots}, {"map_probability", e.map_probability}, {"times_ms", TimesToJson(e.times)}});
    if (request.progress && (i + 1) * 10 >= next_report * n) {
      std::fprintf(stderr, "hallway run: %d/%d frames (%.0f%%), %.1f ms a frame\n", i + 1, n, 100.0 * (i + 1) / n, tally.Summary(0).engine_ms_per_frame);
      while ((i + 1) * 10 >= next_report * n) ++next_report;
    }
  }
  const RunSummary summary = tally.Summary(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  Json doc;
  doc["schema"] = "hallway.run/1";
  doc["sequence"] = sequence.string();
  doc["frames"] = n;
  doc["options"] = ToJson(request.engine);
  doc["engine_ms_per_frame"] = summary.engine_ms_per_frame;
  doc["mean_times_ms"] = {{"tracking", summary.mean_times.tracking_ms}, {"lines", summary.mean_times.lines_ms},
                          {"boundaries", summary.mean_times.boundaries_ms}, {"filter", summary.mean_times.filter_ms}, {"aos", summary.mean_times.aos_ms}};
  doc["per_frame"] = frames;
  WriteJsonFile(run / "summary.json", doc);
  return summary;
}

std::string EvalSummary::OneLine() const {
  char b[320];
  std::snprintf(b, sizeof b, "PSM %s  AOS %s  AOS|PSM wrong %s (seed: 92.18%%, 73.72%%)  angle %.2f deg  offset %.3f m  endpoint %.3f m  (%d frames)",
                Percent(psm_correct).c_str(), Percent(aos_correct).c_str(), Percent(aos_correct_when_psm_wrong).c_str(),
                median_angle_error * 180.0 / 3.14159265358979323846, median_offset_error, median_endpoint_error, frames);
  if (hypothesis_set_frames > 0) return std::string(b) + "  hypothesis set holds the truth " + Percent(hypothesis_set_complete);
  return b;
}

EvalSummary EvaluateRun(const std::filesystem::path& sequence, const std::filesystem::path& run, const std::optional<std::filesystem::path>& out,
                        const ScoreOptions& options) {
  const SequenceReader reader = SequenceReader::Open(sequence);
  if (!reader.is_hallway_format()) ThrowInputError(sequence.string(), "not a hallway sequence (no manifest.json): it holds no truth to score against");
  ScorePool pool(options);
  for (int i = 0; i < reader.size(); ++i) {
    const std::filesystem::path file = run / (FrameStem(i) + ".json");
    if (!std::filesystem::exists(file)) break;  // a run cut short (--max-frames) scores its frames
    const std::optional<FrameTruth> truth = reader.ReadTruth(i);
    if (!truth) ThrowInputError((sequence / "truth" / (FrameStem(i) + ".json")).string(), "missing");
    const EstimateModels est = ReadEstimateFile(file);
    pool.Add(i, est.psm, est.aos, *truth, est.hypothesis_set ? &*est.hypothesis_set : nullptr);
  }
  if (pool.scores().empty()) ThrowInputError(run.string(), "holds no estimate (000000.json) to score");
  const EvalSummary summary = pool.Summary();
  const Json doc = pool.ScoreJson();
  WriteJsonFile(out ? *out : run / "score.json", doc);
  return summary;
}

EvalSummary Pool(const std::vector<EvalSummary>& parts) {
  // Medians cannot be pooled exactly from medians; frame-weighted means of them are reported.
  EvalSummary s;
  double psm = 0, aos = 0, aos_w = 0, angle = 0, offset = 0, endpoint = 0, set_complete = 0, set_walls = 0;
  int wrong = 0, nm = 0;
  for (const EvalSummary& p : parts) {
    s.frames += p.frames;
    if (p.hypothesis_set_frames > 0) {
      s.hypothesis_set_frames += p.hypothesis_set_frames;
      set_complete += p.hypothesis_set_complete * p.hypothesis_set_frames;
      set_walls += p.hypothesis_set_walls * p.hypothesis_set_frames;
    }
    psm += p.psm_correct * p.frames;
    aos += p.aos_correct * p.frames;
    if (p.psm_wrong_frames > 0) aos_w += p.aos_correct_when_psm_wrong * p.psm_wrong_frames;
    wrong += p.psm_wrong_frames;
    if (!std::isnan(p.median_angle_error)) {
      angle += p.median_angle_error * p.frames;
      offset += p.median_offset_error * p.frames;
      endpoint += std::isnan(p.median_endpoint_error) ? 0 : p.median_endpoint_error * p.frames;
      nm += p.frames;
    }
  }
  s.psm_correct = s.frames ? psm / s.frames : std::nan("");
  s.aos_correct = s.frames ? aos / s.frames : std::nan("");
  s.psm_wrong_frames = wrong;
  s.aos_correct_when_psm_wrong = wrong ? aos_w / wrong : std::nan("");
  s.median_angle_error = nm ? angle / nm : std::nan("");
  s.median_offset_error = nm ? offset / nm : std::nan("");
  s.median_endpoint_error = nm ? endpoint / nm : std::nan("");
  s.hypothesis_set_complete = s.hypothesis_set_frames ? set_complete / s.hypothesis_set_frames : std::nan("");
  s.hypothesis_set_walls = s.hypothesis_set_frames ? set_walls / s.hypothesis_set_frames : std::nan("");
  return s;
}

}  // namespace hallway::tools
