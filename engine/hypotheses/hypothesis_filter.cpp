#include "engine/hypotheses/hypothesis_filter.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "engine/geometry/psm_ray_caster.h"

namespace hallway {

bool FilterOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (min_cluster_frames < 1) return fail("filter.min_cluster_frames must be >= 1");
  if (min_evidence_frames < 1 || min_evidence_frames > min_cluster_frames)
    return fail("filter.min_evidence_frames must be in [1, min_cluster_frames]");
  for (double v : {min_cluster_length, slot_offset, slot_overlap, baseboard_gap})
    if (!(v >= 0 && std::isfinite(v))) return fail("filter: lengths must be finite and >= 0");
  if (!(slot_angle > 0 && slot_angle < 1)) return fail("filter.slot_angle must be in (0, 1) rad");
  if (!std::isfinite(wall_log_prior) || !std::isfinite(foot_log_prior)) return fail("filter: log priors must be finite");
  if (!(hidden_fraction >= 0 && hidden_fraction <= 1)) return fail("filter.hidden_fraction must be in [0, 1]");
  if (!(occlusion_margin >= 0 && std::isfinite(occlusion_margin))) return fail("filter.occlusion_margin must be >= 0");
  if (reported_hypotheses < 1 || reported_hypotheses > 100) return fail("filter.reported_hypotheses must be in [1, 100]");
  return true;
}

HypothesisFilter::HypothesisFilter(const FilterOptions& filter, const PsmBuilderOptions& builder, const LikelihoodOptions& likelihood)
    : options_(filter), builder_(builder), likelihood_(likelihood) {
  hypotheses_.push_back(Hypothesis{});
}

double HypothesisFilter::Evidence(int cluster) const {
  const auto it = evidence_.find(cluster);
  return it == evidence_.end() ? 0.0 : it->second;
}

int HypothesisFilter::alternatives() const {
  int n = 0;
  for (const Slot& s : slots_) n += static_cast<int>(s.members.size()) + 1;
  return n;
}

namespace {

bool SameSlot(const LineCluster& a, const LineCluster& b, const FilterOptions& o) {
  if (a.support.empty() || b.support.empty()) return false;
  if (a.free_normal.dot(b.free_normal) < std::cos(o.slot_angle)) return false;
  const double a_lo = a.support.front().lo, a_hi = a.support.back().hi;
  const double b0 = a.Coordinate(b.PointAt(b.support.front().lo)), b1 = a.Coordinate(b.PointAt(b.support.back().hi));
  const double b_lo = std::min(b0, b1), b_hi = std::max(b0, b1);
  const double overlap = std::min(a_hi, b_hi) - std::max(a_lo, b_lo);
  if (overlap < std::min(o.slot_overlap, 0.5 * std::min(a_hi - a_lo, b_hi - b_lo))) return false;
  const double mid = 0.5 * (std::max(a_lo, b_lo) + std::min(a_hi, b_hi));
  return std::abs(b.Distance(a.PointAt(mid))) <= o.slot_offset;
}

// How far (m) b's line lies beyond a's, away from free space, at their overlap.
double Beyond(const LineCluster& a, const LineCluster& b) {
  const double s = 0.5 * (b.support.front().lo + b.support.back().hi);
  return -a.Distance(b.PointAt(s));
}

}  // namespace

void HypothesisFilter::Regroup(const BoundaryMap& map) {
  std::vector<const LineCluster*> eligible;  // every weighed cluster
  for (const LineCluster& c : map.clusters())
    if (c.frames >= options_.min_evidence_frames) eligible.push_back(&c);
  // Connected components of the slot relation (union-find over indices).
  std::vector<std::size_t> parent(eligible.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < eligible.size(); ++i)
    for (std::size_t j = i + 1; j < eligible.size(); ++j)
      if (SameSlot(*eligible[i], *eligible[j], options_)) parent[find(i)] = find(j);
  std::map<std::size_t, Slot> groups;
  for (std::size_t i = 0; i < eligible.size(); ++i) groups[find(i)].members.push_back(eligible[i]);
  slots_.clear();
  for (auto& [root, slot] : groups) {
    std::sort(slot.members.begin(), slot.members.end(), [](const LineCluster* a, const LineCluster* b) { return a->id < b->id; });
    // The preferred member: the foot of the wall by the geometry.
    std::size_t best = 0;
    for (std::size_t k = 1; k < slot.members.size(); ++k) {
      const double beyond = Beyond(*slot.members[best], *slot.members[k]);
      const bool prefer = std::abs(beyond) < options_.baseboard_gap ? beyond < 0 : beyond > 0;
      if (prefer) best = k;
    }
    slot.preferred = static_cast<int>(best);
    slots_.push_back(std::move(slot));
  }
}

double HypothesisFilter::Prior(const Slot& slot, std::size_t member) const {
  return options_.wall_log_prior + (static_cast<int>(member) == slot.preferred ? options_.foot_log_prior : 0.0);
}

bool HypothesisFilter::Eligible(const LineCluster& m) const {
  return m.frames >= options_.min_cluster_frames && m.supported_length() >= options_.min_cluster_length;
}

bool HypothesisFilter::Hidden(const LineCluster& m) const { return std::binary_search(hidden_.begin(), hidden_.end(), m.id); }

bool HypothesisFilter::Pickable(const LineCluster& m) const { return Eligible(m) && !Hidden(m); }

std::vector<int> HypothesisFilter::Picks() const {
  std::vector<int> picks;
  for (const Slot& s : slots_) {
    int pick = -1;
    double best = 0.0;  // "no wall"
    for (std::size_t k = 0; k < s.members.size(); ++k) {
      if (!Pickable(*s.members[k])) continue;
      const double score = Prior(s, k) + Evidence(s.members[k]->id);
      if (score > best) best = score, pick = static_cast<int>(k);
    }
    picks.push_back(pick);
  }
  return picks;
}

std::vector<int> HypothesisFilter::WallsOf(const std::vector<int>& picks) const {
  std::vector<int> walls;
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (picks[i] >= 0) walls.push_back(slots_[i].members[static_cast<std::size_t>(picks[i])]->id);
  std::sort(walls.begin(), walls.end());
  return walls;
}

void HypothesisFilter::Step(const BoundaryMap& map, const std::vector<std::pair<int, int>>& merges, const PinholeIntrinsics& K,
                            const TrackPairs& pairs) {
  // 1. Evidence follows merged clusters (the stronger of the two is kept).
  for (const auto& [from, into] : merges) {
    const auto it = evidence_.find(from);
    if (it == evidence_.end()) continue;
    const double a = it->second;
    evidence_.erase(it);
    auto [jt, inserted] = evidence_.emplace(into, a);
    if (!inserted && std::abs(a) > std::abs(jt->second)) jt->second = a;
  }
  // 2. Slots from the eligible clusters, and what the others hide.
  Regroup(map);
  FindHidden(map);
  // 3. Each slot's alternatives against the MAP of the others.
  if (!pairs.pairs.empty()) {
    const std::vector<int> picks = Picks();
    const Vec3 c3 = pairs.T_world_before.translation();
    const Vec2 camera(c3.x(), c3.y());
    // Each track's map ray at the earlier frame, and how far it runs before
    // it meets the ground (in units of the ray), once for all slots.
    struct MapRay {
      Vec2 dir;
      double reach;
    };
    std::vector<std::optional<MapRay>> rays;
    rays.reserve(pairs.pairs.size());
    for (const TrackPair& p : pairs.pairs) {
      const Vec3 r = pairs.T_world_before.linear() * K.Ray(p.uv_before.x(), p.uv_before.y());
      const Vec2 r2(r.x(), r.y());
      if (r2.norm() < 1e-9 || r.z() > -std::sin(likelihood_.min_depression) * r.norm())
        rays.emplace_back();
      else
        rays.push_back(MapRay{r2, r.z() < 0 ? -c3.z() / r.z() : 1e9});
    }
    const double pad = builder_.corner_snap + 0.1;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      const Slot& slot = slots_[i];
      std::vector<Segment2> extents;
      for (const LineCluster* m : slot.members)
        extents.push_back({m->PointAt(m->support.front().lo - pad), m->PointAt(m->support.back().hi + pad)});
      // The tracks whose map ray (up to where it meets the ground) crosses a member.
      TrackPairs relevant;
      relevant.frame_before = pairs.frame_before;
      relevant.T_world_before = pairs.T_world_before;
      relevant.T_world_now = pairs.T_world_now;
      for (std::size_t k = 0; k < pairs.pairs.size(); ++k) {
        if (!rays[k]) continue;
        bool crosses = false;
        for (const Segment2& s : extents)
          if (const auto t = RaySegmentHit(camera, rays[k]->dir, s); t && *t <= rays[k]->reach) crosses = true;
        if (crosses) relevant.pairs.push_back(pairs.pairs[k]);
      }
      if (relevant.pairs.empty()) continue;
      std::vector<int> alt = picks;
      alt[i] = -1;
      const double none = TrackLogLikelihood(BuildPsm(map, WallsOf(alt), builder_), K, relevant, likelihood_);
      for (std::size_t k = 0; k < slot.members.size(); ++k) {
        alt[i] = static_cast<int>(k);
        const double with = TrackLogLikelihood(BuildPsm(map, WallsOf(alt), builder_), K, relevant, likelihood_);
        evidence_[slot.members[k]->id] += likelihood_.tempering * (with - none);
      }
    }
  }
  Report(map);
}

void HypothesisFilter::FindHidden(const BoundaryMap& map) {
  hidden_.clear();
  const std::vector<int> picks = Picks();
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    // The MAP without this slot: what could hide its members.
    std::vector<int> others = picks;
    others[i] = -1;
    const Psm context = BuildPsm(map, WallsOf(others), builder_);
    const PsmRayCaster caster(context);
    for (const LineCluster* m : slots_[i].members) {
      if (m->sightings.empty()) continue;
      int hidden = 0;
      for (const Sighting& s : m->sightings) {
        const Vec2 ray = s.point - s.camera;
        const double dist = ray.norm();
        if (dist < 1e-6) continue;
        const auto hit = caster.Cast(s.camera, ray / dist, 1e-6);
        // Only a wall the tracks support at least as well can hide it: a
        // weak wall in front must not hide a strong one.
        if (hit && hit->t < dist - options_.occlusion_margin &&
            Evidence(context.walls[static_cast<std::size_t>(hit->wall)].id) >= Evidence(m->id))
          ++hidden;
      }
      if (hidden > options_.hidden_fraction * static_cast<double>(m->sightings.size())) hidden_.push_back(m->id);
    }
  }
  std::sort(hidden_.begin(), hidden_.end());
}

void HypothesisFilter::Report(const BoundaryMap& map) {
  const std::vector<int> picks = Picks();
  auto score = [&](const std::vector<int>& p) {
    double s = 0;
    for (std::size_t i = 0; i < slots_.size(); ++i)
      if (p[i] >= 0) s += Prior(slots_[i], static_cast<std::size_t>(p[i])) + Evidence(slots_[i].members[static_cast<std::size_t>(p[i])]->id);
    return s;
  };
  hypotheses_.clear();
  hypotheses_.push_back({WallsOf(picks), score(picks), -1});
  // Rivals: each slot flipped to its runner-up alternative.
  std::vector<Hypothesis> rivals;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Slot& s = slots_[i];
    int runner = -2;
    double runner_score = -1e300;
    for (int k = -1; k < static_cast<int>(s.members.size()); ++k) {
      if (k == picks[i]) continue;
      if (k >= 0 && !Pickable(*s.members[static_cast<std::size_t>(k)])) continue;
      const double sc = k < 0 ? 0.0 : Prior(s, static_cast<std::size_t>(k)) + Evidence(s.members[static_cast<std::size_t>(k)]->id);
      if (sc > runner_score) runner_score = sc, runner = k;
    }
    if (runner == -2) continue;
    std::vector<int> p = picks;
    p[i] = runner;
    const int flipped = runner >= 0 ? s.members[static_cast<std::size_t>(runner)]->id : s.members[static_cast<std::size_t>(picks[i])]->id;
    rivals.push_back({WallsOf(p), score(p), flipped});
  }
  std::sort(rivals.begin(), rivals.end(), [](const Hypothesis& a, const Hypothesis& b) {
    if (a.log_posterior != b.log_posterior) return a.log_posterior > b.log_posterior;
    return a.flipped_cluster < b.flipped_cluster;
  });
  for (const Hypothesis& h : rivals) {
    if (static_cast<int>(hypotheses_.size()) >= options_.reported_hypotheses) break;
    hypotheses_.push_back(h);
  }
  best_psm_ = BuildPsm(map, hypotheses_.front().walls, builder_);
}

std::vector<ClusterVerdict> HypothesisFilter::Explain() const {
  const std::vector<int> picks = Picks();
  std::vector<ClusterVerdict> out;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Slot& s = slots_[i];
    for (std::size_t k = 0; k < s.members.size(); ++k) {
      const LineCluster& m = *s.members[k];
      ClusterVerdict v;
      v.id = m.id;
      v.slot = static_cast<int>(i);
      v.eligible = Eligible(m);
      v.hidden = Hidden(m);
      v.picked = picks[i] == static_cast<int>(k);
      v.prior = Prior(s, k);
      v.evidence = Evidence(m.id);
      out.push_back(v);
    }
  }
  return out;
}

std::vector<double> HypothesisFilter::Probabilities() const {
  std::vector<double> p;
  double sum = 0;
  const double best = hypotheses_.front().log_posterior;
  for (const Hypothesis& h : hypotheses_) {
    p.push_back(std::exp(h.log_posterior - best));
    sum += p.back();
  }
  for (double& v : p) v /= sum;
  return p;
}

}  // namespace hallway
