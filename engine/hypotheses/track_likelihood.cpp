#include "engine/hypotheses/track_likelihood.h"

#include <cmath>
#include <numbers>

#include "engine/geometry/back_projection.h"
#include "engine/geometry/psm_ray_caster.h"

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

std::vector<double> TrackLogLikelihoods(const Psm& psm, const PinholeIntrinsics& K, const TrackPairs& pairs, const LikelihoodOptions& o) {
  const PsmRayCaster caster(psm);
  const double sigma = o.sigma_px * K.width / 965.0;
  const double outlier = (1.0 - o.inlier_weight) / (static_cast<double>(K.width) * K.height);
  const double norm = o.inlier_weight / (2.0 * std::numbers::pi * sigma * sigma);
  const double log_outlier = std::log(outlier);
  const Isometry3 T_now_world = pairs.T_world_now.inverse();
  std::vector<double> out;
  out.reserve(pairs.pairs.size());
  for (const TrackPair& p : pairs.pairs) {
    const PixelSurface s = caster.SurfaceAt(K, pairs.T_world_before, p.uv_before);
    if (s.kind == PixelSurface::Kind::kNothing) {
      out.push_back(log_outlier);
      continue;
    }
    const auto predicted = ProjectWorld(K, T_now_world, s.p_world);
    if (!predicted) {
      out.push_back(log_outlier);
      continue;
    }
    const double e2 = (*predicted - p.uv_now).squaredNorm();
    out.push_back(std::log(norm * std::exp(-0.5 * e2 / (sigma * sigma)) + outlier));
  }
  return out;
}

double TrackLogLikelihood(const Psm& psm, const PinholeIntrinsics& K, const TrackPairs& pairs, const LikelihoodOptions& o) {
  double sum = 0;
  for (double l : TrackLogLikelihoods(psm, K, pairs, o)) sum += l;
  return sum;
}

}  // namespace hallway
