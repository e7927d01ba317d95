#include "tools/run/run_tally.h"

#include <algorithm>
#include <cmath>

namespace hallway::tools {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void RunTally::Add(const Estimate& e, double step_ms) {
  ++frames_;
  engine_ms_ += step_ms;
  sum_.tracking_ms += e.times.tracking_ms;
  sum_.lines_ms += e.times.lines_ms;
  sum_.boundaries_ms += e.times.boundaries_ms;
  sum_.filter_ms += e.times.filter_ms;
  sum_.aos_ms += e.times.aos_ms;
  max_hypotheses_ = std::max(max_hypotheses_, e.alternatives);
}

RunSummary RunTally::Summary(double seconds) const {
  RunSummary s;
  s.frames = frames_;
  s.seconds = seconds;
  s.max_hypotheses = max_hypotheses_;
  s.mean_times = sum_;
  if (frames_ > 0) {
    s.engine_ms_per_frame = engine_ms_ / frames_;
    for (double* v : {&s.mean_times.tracking_ms, &s.mean_times.lines_ms, &s.mean_times.boundaries_ms, &s.mean_times.filter_ms, &s.mean_times.aos_ms})
      *v /= frames_;
  }
  return s;
}

const FrameScore& ScorePool::Add(int frame, const Psm& psm, const Aos& aos, const FrameTruth& truth, const Psm* hypothesis_set) {
  if (hypothesis_set)
    if (const Coverage c = CoverTruthWalls(*hypothesis_set, truth.psm, truth.region, options_); c.truth_walls > 0) coverage_.push_back(c);
  FrameScore f;
  f.frame = frame;
  f.psm = ScorePsm(psm, truth.psm, truth.region, options_);
  f.aos = ScoreAos(aos, truth.aos, options_);
  scores_.push_back(std::move(f));
  return scores_.back();
}

EvalSummary ScorePool::Summary() const {
  int psm_ok = 0, aos_ok = 0, psm_wrong = 0, aos_ok_psm_wrong = 0;
  std::vector<double> angle, offset, endpoint;
  for (const FrameScore& f : scores_) {
    psm_ok += f.psm.correct;
    aos_ok += f.aos.correct;
    if (!f.psm.correct) {
      ++psm_wrong;
      aos_ok_psm_wrong += f.aos.correct;
    }
    angle.insert(angle.end(), f.psm.angle_errors.begin(), f.psm.angle_errors.end());
    offset.insert(offset.end(), f.psm.offset_errors.begin(), f.psm.offset_errors.end());
    endpoint.insert(endpoint.end(), f.psm.endpoint_errors.begin(), f.psm.endpoint_errors.end());
  }
  const int frames = static_cast<int>(scores_.size());
  EvalSummary s;
  s.frames = frames;
  s.psm_correct = frames ? static_cast<double>(psm_ok) / frames : std::nan("");
  s.aos_correct = frames ? static_cast<double>(aos_ok) / frames : std::nan("");
  s.psm_wrong_frames = psm_wrong;
  s.aos_correct_when_psm_wrong = psm_wrong ? static_cast<double>(aos_ok_psm_wrong) / psm_wrong : std::nan("");
  s.median_angle_error = Median(std::move(angle));
  s.median_offset_error = Median(std::move(offset));
  s.median_endpoint_error = Median(std::move(endpoint));
  int complete = 0, truth_walls = 0, covered = 0;
  for (const Coverage& c : coverage_) complete += c.complete(), truth_walls += c.truth_walls, covered += c.covered;
  s.hypothesis_set_frames = static_cast<int>(coverage_.size());
  s.hypothesis_set_complete = coverage_.empty() ? std::nan("") : static_cast<double>(complete) / static_cast<double>(coverage_.size());
  s.hypothesis_set_walls = truth_walls ? static_cast<double>(covered) / truth_walls : std::nan("");
  return s;
}

Json ScorePool::ScoreJson() const {
  const EvalSummary summary = Summary();
  Json doc = ToJson(Summarize(scores_), options_);
  doc["headline"] = {{"psm_correct", summary.psm_correct},
                     {"aos_correct", summary.aos_correct},
                     {"aos_correct_when_psm_wrong", std::isnan(summary.aos_correct_when_psm_wrong) ? Json(nullptr) : Json(summary.aos_correct_when_psm_wrong)},
                     {"median_angle_error", summary.median_angle_error},
                     {"median_offset_error", summary.median_offset_error},
                     {"median_endpoint_error", summary.median_endpoint_error},
                     {"hypothesis_set_frames", summary.hypothesis_set_frames},
                     {"hypothesis_set_complete", std::isnan(summary.hypothesis_set_complete) ? Json(nullptr) : Json(summary.hypothesis_set_complete)},
                     {"hypothesis_set_walls", std::isnan(summary.hypothesis_set_walls) ? Json(nullptr) : Json(summary.hypothesis_set_walls)},
                     {"seed_psm_correct", 0.9218},
                     {"seed_aos_correct_when_psm_wrong", 0.7372}};
  return doc;
}

}  // namespace hallway::tools
