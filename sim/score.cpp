#include "sim/score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>

#include "engine/aos/aos_paths.h"
#include "engine/core/error.h"
#include "engine/geometry/convex.h"
#include "sim/region.h"
#include "sim/score_options_json.h"

namespace hallway {
namespace {

std::string Fmt(const char* format, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// A segment clipped to the region; cut[k]: end k was cut by the region.
struct Clipped {
  Vec2 p[2];
  EndpointType type[2];
  bool cut[2];
};

struct ClippedWall {
  int id = 0;
  Vec2 free_normal = Vec2::Zero();
  Vec2 dir = Vec2::Zero();  // first -> second of its segments
  Line2 line;
  std::vector<Clipped> segments;
};

std::vector<ClippedWall> Clip(const Psm& psm, const std::vector<Vec2>& region, double min_length) {
  std::vector<ClippedWall> out;
  for (const Wall& w : psm.walls) {
    ClippedWall c;
    c.id = w.id;
    c.line = w.line;
    for (const WallSegment& s : w.segments) {
      const auto r = ClipToConvex(s.first.p, s.second.p, region);
      if (!r) continue;
      const Vec2 d = s.second.p - s.first.p;
      Clipped k;
      k.p[0] = s.first.p + r->first * d;
      k.p[1] = s.first.p + r->second * d;
      if ((k.p[1] - k.p[0]).norm() < min_length) continue;
      k.type[0] = s.first.type;
      k.type[1] = s.second.type;
      k.cut[0] = r->first > 1e-9;
      k.cut[1] = r->second < 1 - 1e-9;
      c.segments.push_back(k);
      if (c.dir.isZero()) {
        c.dir = d.normalized();
        c.free_normal = -Perp(c.dir);
      }
    }
    if (!c.segments.empty()) out.push_back(std::move(c));
  }
  return out;
}

double AngleBetween(const Vec2& a, const Vec2& b) { return std::abs(std::atan2(Cross(a, b), a.dot(b))); }

}  // namespace

bool ScoreOptions::IsValid(std::string* why) const {
  auto ok = [](double x) { return std::isfinite(x) && x > 0; };
  if (!ok(angle_tolerance) || !ok(offset_tolerance) || !ok(endpoint_tolerance) || !ok(psi_tolerance)) {
    if (why) *why = "tolerances must be finite and > 0";
    return false;
  }
  if (!(psi_tie >= 0 && psi_tie < psi_tolerance)) {
    if (why) *why = "psi_tie must be in [0, psi_tolerance)";
    return false;
  }
  return true;
}

namespace {

// Whether estimated wall e matches truth wall t within the tolerances; the
// cost of the match (normalised angle + offset).
std::optional<double> MatchCost(const ClippedWall& t, const ClippedWall& e, const ScoreOptions& o, double* angle_out = nullptr,
                                double* offset_out = nullptr) {
  const Vec2 mid = 0.5 * (t.segments.front().p[0] + t.segments.back().p[1]);
  const double angle = AngleBetween(t.free_normal, e.free_normal);
  if (angle > o.angle_tolerance) return std::nullopt;
  const double offset = std::abs(e.line.SignedDistance(mid));
  if (offset > o.offset_tolerance) return std::nullopt;
  if (angle_out) *angle_out = angle;
  if (offset_out) *offset_out = offset;
  return angle / o.angle_tolerance + offset / o.offset_tolerance;
}

}  // namespace

Coverage CoverTruthWalls(const Psm& candidates, const Psm& truth, const std::vector<Vec2>& region, const ScoreOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) ThrowInputError("score", why);
  const std::vector<ClippedWall> t = Clip(truth, region, o.endpoint_tolerance);
  const std::vector<ClippedWall> e = Clip(candidates, region, o.endpoint_tolerance);
  Coverage c;
  c.truth_walls = static_cast<int>(t.size());
  for (const ClippedWall& tw : t)
    c.covered += std::any_of(e.begin(), e.end(), [&](const ClippedWall& ew) { return MatchCost(tw, ew, o).has_value(); });
  return c;
}

PsmScore ScorePsm(const Psm& estimate, const Psm& truth, const std::vector<Vec2>& region, const ScoreOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) ThrowInputError("score", why);
  PsmScore score;
  const std::vector<ClippedWall> t = Clip(truth, region, o.endpoint_tolerance);
  const std::vector<ClippedWall> e = Clip(estimate, region, o.endpoint_tolerance);
  score.truth_walls = static_cast<int>(t.size());
  score.estimate_walls = static_cast<int>(e.size());

  // Candidate pairs within tolerance, matched greedily by normalised cost.
  struct Pair {
    std::size_t ti, ei;
    double angle, offset, cost;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < t.size(); ++i)
    for (std::size_t j = 0; j < e.size(); ++j) {
      double angle = 0, offset = 0;
      if (const auto cost = MatchCost(t[i], e[j], o, &angle, &offset)) pairs.push_back({i, j, angle, offset, *cost});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
  std::vector<int> t_match(t.size(), -1), e_match(e.size(), -1);
  std::vector<const Pair*> chosen;
  for (const Pair& p : pairs) {
    if (t_match[p.ti] >= 0 || e_match[p.ei] >= 0) continue;
    t_match[p.ti] = static_cast<int>(p.ei);
    e_match[p.ei] = static_cast<int>(p.ti);
    chosen.push_back(&p);
  }
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t_match[i] < 0) score.reasons.push_back("truth wall " + std::to_string(t[i].id) + " has no matching estimated wall");
  for (std::size_t j = 0; j < e.size(); ++j)
    if (e_match[j] < 0) score.reasons.push_back("estimated wall " + std::to_string(e[j].id) + " matches no truth wall");

  for (const Pair* p : chosen) {
    ++score.matched_walls;
    score.angle_errors.push_back(p->angle);
    score.offset_errors.push_back(p->offset);
    const ClippedWall& tw = t[p->ti];
    ClippedWall ew = e[p->ei];
    const std::string name = "wall " + std::to_string(tw.id) + " (estimated " + std::to_string(ew.id) + ")";
    // Order the estimated segments along the truth wall's direction.
    std::sort(ew.segments.begin(), ew.segments.end(), [&](const Clipped& a, const Clipped& b) { return tw.dir.dot(a.p[0]) < tw.dir.dot(b.p[0]); });
    if (ew.segments.size() != tw.segments.size()) {
      score.reasons.push_back(name + ": " + std::to_string(ew.segments.size()) + " segments, truth has " + std::to_string(tw.segments.size()));
      continue;
    }
    for (std::size_t k = 0; k < tw.segments.size(); ++k) {
      const Clipped& a = tw.segments[k];
      const Clipped& b = ew.segments[k];
      for (int end = 0; end < 2; ++end) {
        const double err = (a.p[end] - b.p[end]).norm();
        const std::string where = name + " segment " + std::to_string(k) + (end == 0 ? " first" : " second") + " endpoint";
        if (!a.cut[end] && !b.cut[end]) score.endpoint_errors.push_back(err);
        if (err > o.endpoint_tolerance) score.reasons.push_back(where + Fmt(": %.3f m from the truth (tolerance %.2f m)", err, o.endpoint_tolerance));
        if (!a.cut[end] && !b.cut[end] && a.type[end] != b.type[end])
          score.reasons.push_back(where + ": " + ToString(b.type[end]) + ", truth " + ToString(a.type[end]));
      }
    }
  }
  score.correct = score.reasons.empty();
  return score;
}

AosScore ScoreAos(const Aos& estimate, const Aos& truth, const ScoreOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) ThrowInputError("score", why);
  AosScore score;
  auto tied = [&o](std::vector<Opportunity> star) {
    OrderTiesByType(star, o.psi_tie, [](const Opportunity& x) { return x.gateway.psi; }, [](const Opportunity& x) { return x.type; });
    return star;
  };
  const std::vector<Opportunity> T = tied(truth.opportunities);
  const std::vector<Opportunity> E = tied(estimate.opportunities);
  score.truth_opportunities = static_cast<int>(T.size());
  score.estimate_opportunities = static_cast<int>(E.size());
  if (T.size() != E.size()) {
    score.reasons.push_back(std::to_string(E.size()) + " opportunities, truth has " + std::to_string(T.size()));
    return score;
  }
  const std::size_t n = T.size();
  if (n == 0) {
    score.correct = true;
    return score;
  }
  double best_sum = std::numeric_limits<double>::infinity();
  std::vector<std::string> best_reasons;
  bool found = false;
  for (std::size_t r = 0; r < n; ++r) {
    std::vector<std::string> reasons;
    std::vector<double> errs;
    for (std::size_t i = 0; i < n; ++i) {
      const Opportunity& a = T[i];
      const Opportunity& b = E[(i + r) % n];
      const double err = std::abs(WrapAngle(a.gateway.psi - b.gateway.psi));
      errs.push_back(err);
      if (a.type != b.type) reasons.push_back("opportunity " + std::to_string(i) + ": " + ToString(b.type) + ", truth " + ToString(a.type));
      if (err > o.psi_tolerance)
        reasons.push_back("opportunity " + std::to_string(i) + Fmt(": direction off by %.1f deg (tolerance %.1f deg)", err * 180 / std::numbers::pi, o.psi_tolerance * 180 / std::numbers::pi));
      for (std::size_t j = i + 1; j < n; ++j) {
        const Opportunity& a2 = T[j];
        const Opportunity& b2 = E[(j + r) % n];
        const bool same_t = a.path == a2.path, same_e = b.path == b2.path;
        if (same_t != same_e) {
          reasons.push_back("opportunities " + std::to_string(i) + " and " + std::to_string(j) + (same_t ? ": on one path in the truth, not in the estimate" : ": on one path in the estimate, not in the truth"));
        } else if (same_t && ((a.direction != a2.direction) != (b.direction != b2.direction))) {
          reasons.push_back("opportunities " + std::to_string(i) + " and " + std::to_string(j) + ": path directions differ from the truth");
        }
      }
    }
    double sum = 0;
    for (double x : errs) sum += x;
    const bool ok = reasons.empty();
    // Prefer a rotation that matches; among equals, the smallest psi error.
    if ((ok && !found) || ((ok == found) && sum < best_sum)) {
      found = found || ok;
      best_sum = sum;
      best_reasons = reasons;
      score.psi_errors = errs;
    }
  }
  score.correct = found;
  if (!found) score.reasons = best_reasons;
  return score;
}

SequenceScore Summarize(std::vector<FrameScore> frames) {
  SequenceScore s;
  s.frames = std::move(frames);
  if (s.frames.empty()) return s;
  int psm_ok = 0, aos_ok = 0;
  auto acc = [](const std::vector<double>& v, double* sum, double* mx, int* n) {
    for (double x : v) {
      *sum += x;
      *mx = std::max(*mx, x);
      ++*n;
    }
  };
  double sa = 0, so = 0, se = 0, sp = 0;
  int na = 0, no = 0, ne = 0, np = 0;
  for (const FrameScore& f : s.frames) {
    psm_ok += f.psm.correct;
    aos_ok += f.aos.correct;
    acc(f.psm.angle_errors, &sa, &s.max_angle_error, &na);
    acc(f.psm.offset_errors, &so, &s.max_offset_error, &no);
    acc(f.psm.endpoint_errors, &se, &s.max_endpoint_error, &ne);
    acc(f.aos.psi_errors, &sp, &s.max_psi_error, &np);
  }
  const double n = static_cast<double>(s.frames.size());
  s.psm_correct_fraction = psm_ok / n;
  s.aos_correct_fraction = aos_ok / n;
  s.mean_angle_error = na ? sa / na : 0.0;
  s.mean_offset_error = no ? so / no : 0.0;
  s.mean_endpoint_error = ne ? se / ne : 0.0;
  s.mean_psi_error = np ? sp / np : 0.0;
  return s;
}

Json ToJson(const SequenceScore& score, const ScoreOptions& o) {
  Json frames = Json::array();
  for (const FrameScore& f : score.frames) {
    frames.push_back({{"frame", f.frame},
                      {"psm", {{"correct", f.psm.correct}, {"reasons", f.psm.reasons}, {"truth_walls", f.psm.truth_walls},
                               {"estimate_walls", f.psm.estimate_walls}, {"matched_walls", f.psm.matched_walls},
                               {"angle_errors", f.psm.angle_errors}, {"offset_errors", f.psm.offset_errors},
                               {"endpoint_errors", f.psm.endpoint_errors}}},
                      {"aos", {{"correct", f.aos.correct}, {"reasons", f.aos.reasons},
                               {"truth_opportunities", f.aos.truth_opportunities},
                               {"estimate_opportunities", f.aos.estimate_opportunities}, {"psi_errors", f.aos.psi_errors}}}});
  }
  return {{"schema", "hallway.score/1"},
          {"options", ToJson(o)},
          {"summary", {{"frames", score.frames.size()}, {"psm_correct_fraction", score.psm_correct_fraction},
                       {"aos_correct_fraction", score.aos_correct_fraction},
                       {"mean_angle_error", score.mean_angle_error}, {"max_angle_error", score.max_angle_error},
                       {"mean_offset_error", score.mean_offset_error}, {"max_offset_error", score.max_offset_error},
                       {"mean_endpoint_error", score.mean_endpoint_error}, {"max_endpoint_error", score.max_endpoint_error},
                       {"mean_psi_error", score.mean_psi_error}, {"max_psi_error", score.max_psi_error}}},
          {"frames", frames}};
}

}  // namespace hallway
