#include "engine/hypotheses/track_likelihood.h"

#include <cmath>
#include <numbers>

#include "engine/geometry/back_projection.h"

namespace hallway {

bool LikelihoodOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(sigma_px > 0 && std::isfinite(sigma_px))) return fail("likelihood.sigma_px must be > 0");
  if (!(inlier_weight > 0 && inlier_weight < 1)) return fail("likelihood.inlier_weight must be in (0, 1)");
  if (frame_gap < 1 || frame_gap > 100) return fail("likelihood.frame_gap must be in [1, 100]");
  if (!(tempering > 0 && tempering <= 1)) return fail("likelihood.tempering must be in (0, 1]");
  if (!(min_depression >= -std::numbers::pi / 2 && min_depression < std::numbers::pi / 2))
    return fail("likelihood.min_depression must be in [-pi/2, pi/2) rad");
  if (!(unmodeled_min_range >= 0 && std::isfinite(unmodeled_min_range))) return fail("likelihood.unmodeled_min_range must be >= 0 m");
  return true;
}

TrackPairs PairTracks(const std::vector<Track>& tracks, const std::deque<std::pair<int, Isometry3>>& poses, int frame, int gap) {
  TrackPairs out;
  const int before = frame - gap;
  for (const auto& [f, T] : poses) {
    if (f == before) out.T_world_before = T, out.frame_before = f;
    if (f == frame) out.T_world_now = T;
  }
  if (out.frame_before < 0) return out;
  for (const Track& t : tracks) {
    if (t.newest().frame != frame) continue;
    for (const TrackObservation& o : t.history)
      if (o.frame == before) {
        out.pairs.push_back({o.uv, t.newest().uv, t.id});
        break;
      }
  }
  return out;
}

TrackScorer::TrackScorer(const PinholeIntrinsics& K, const TrackPairs& pairs, const LikelihoodOptions& o)
    : K_(K), T_world_before_(pairs.T_world_before), T_now_world_(pairs.T_world_now.inverse()) {
  sigma_ = o.sigma_px * K.width / 965.0;
  unmodeled_min_range_ = o.unmodeled_min_range;
  inlier_weight_ = o.inlier_weight;
  outlier_ = (1.0 - o.inlier_weight) / (static_cast<double>(K.width) * K.height);
  norm_ = o.inlier_weight / (2.0 * std::numbers::pi * sigma_ * sigma_);
  log_outlier_ = std::log(outlier_);
}

double TrackScorer::UnmodeledLogLikelihood(const TrackPair& p) const {
  if (!(unmodeled_min_range_ > 0)) return log_outlier_;
  // The ray through the earlier pixel, reprojected now: from its point at
  // the range to its point at infinity (the image of its direction).
  const Vec3 ray = (T_world_before_.linear() * K_.Ray(p.uv_before.x(), p.uv_before.y())).normalized();
  const auto a = ProjectWorld(K_, T_now_world_, T_world_before_.translation() + unmodeled_min_range_ * ray);
  const Vec3 d = T_now_world_.linear() * ray;
  if (!a || !(d.z() > PinholeIntrinsics::kMinDepth)) return log_outlier_;
  const Vec2 b = K_.Project(d).value();
  const Vec2 ab = b - *a;
  const double length = ab.norm();
  const Vec2 q = p.uv_now - *a;
  const auto gauss = [&](double x) { return std::exp(-0.5 * x * x / (sigma_ * sigma_)) / (std::sqrt(2 * std::numbers::pi) * sigma_); };
  // A ray that reprojects to a point (pure rotation): a Gaussian at it.
  if (length <= 1e-6 * sigma_) return std::log(inlier_weight_ * gauss(q.x()) * gauss(q.y()) + outlier_);
  // A Gaussian across the reprojected ray, times a uniform along it
  // convolved with the Gaussian.
  const Vec2 along = ab / length;
  const double t = q.dot(along), across = Cross(along, q);
  const auto Phi = [&](double x) { return 0.5 * std::erfc(-x / (sigma_ * std::numbers::sqrt2)); };
  return std::log(inlier_weight_ * gauss(across) * ((Phi(t) - Phi(t - length)) / length) + outlier_);
}

double TrackScorer::LogLikelihood(const PsmRayCaster& caster, const TrackPair& p) const {
  const PixelSurface s = caster.SurfaceAt(K_, T_world_before_, p.uv_before);
  if (s.kind == PixelSurface::Kind::kNothing) return UnmodeledLogLikelihood(p);
  const auto predicted = ProjectWorld(K_, T_now_world_, s.p_world);
  if (!predicted) return log_outlier_;
  const double e2 = (*predicted - p.uv_now).squaredNorm();
  return std::log(norm_ * std::exp(-0.5 * e2 / (sigma_ * sigma_)) + outlier_);
}

std::vector<double> TrackLogLikelihoods(const Psm& psm, const PinholeIntrinsics& K, const TrackPairs& pairs, const LikelihoodOptions& o) {
  const PsmRayCaster caster(psm);
  const TrackScorer scorer(K, pairs, o);
  std::vector<double> out;
  out.reserve(pairs.pairs.size());
  for (const TrackPair& p : pairs.pairs) out.push_back(scorer.LogLikelihood(caster, p));
  return out;
}

double TrackLogLikelihood(const Psm& psm, const PinholeIntrinsics& K, const TrackPairs& pairs, const LikelihoodOptions& o) {
  double sum = 0;
  for (double l : TrackLogLikelihoods(psm, K, pairs, o)) sum += l;
  return sum;
}

}  // namespace hallway
