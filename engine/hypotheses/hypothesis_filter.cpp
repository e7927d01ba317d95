#include "engine/hypotheses/hypothesis_filter.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <numeric>
#include <optional>

#include "engine/geometry/psm_ray_caster.h"
#include "engine/hypotheses/alternative_cache.h"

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
  if (!std::isfinite(wall_log_prior) || !std::isfinite(foot_log_prior) || !std::isfinite(short_log_prior) ||
      !std::isfinite(untested_log_prior) || !std::isfinite(alike_log_prior) || !std::isfinite(band_top_log_prior))
    return fail("filter: log priors must be finite");
  if (!(short_length >= 0 && std::isfinite(short_length))) return fail("filter.short_length must be >= 0");
  if (untested_frames < 0) return fail("filter.untested_frames must be >= 0");
  if (!(hidden_fraction >= 0 && hidden_fraction <= 1)) return fail("filter.hidden_fraction must be in [0, 1]");
  if (!(occlusion_margin >= 0 && std::isfinite(occlusion_margin))) return fail("filter.occlusion_margin must be >= 0");
  if (!(context_radius > 0)) return fail("filter.context_radius must be > 0");
  if (seen_through_sightings < 0) return fail("filter.seen_through_sightings must be >= 0");
  if (!(seen_through_margin >= 0 && std::isfinite(seen_through_margin))) return fail("filter.seen_through_margin must be >= 0");
  if (!(seen_through_width > 0 && std::isfinite(seen_through_width))) return fail("filter.seen_through_width must be > 0");
  if (!(seen_through_fraction >= 0 && seen_through_fraction <= 1)) return fail("filter.seen_through_fraction must be in [0, 1]");
  if (!(seen_through_keep_evidence >= 0 && std::isfinite(seen_through_keep_evidence))) return fail("filter.seen_through_keep_evidence must be finite and >= 0");
  if (!std::isfinite(floor_line_evidence)) return fail("filter.floor_line_evidence must be finite");
  if (!(floor_line_margin >= 0 && std::isfinite(floor_line_margin))) return fail("filter.floor_line_margin must be >= 0");
  if (!(floor_line_width >= 0 && std::isfinite(floor_line_width))) return fail("filter.floor_line_width must be >= 0");
  if (!(extra_min_evidence >= 0 && std::isfinite(extra_min_evidence))) return fail("filter.extra_min_evidence must be finite and >= 0");
  if (!(equivalent_sigmas >= 0 && std::isfinite(equivalent_sigmas))) return fail("filter.equivalent_sigmas must be finite and >= 0");
  if (!(equivalent_precision >= 1 && std::isfinite(equivalent_precision))) return fail("filter.equivalent_precision must be finite and >= 1");
  if (!(equivalent_margin >= 0 && std::isfinite(equivalent_margin))) return fail("filter.equivalent_margin must be finite and >= 0");
  if (reported_hypotheses < 1 || reported_hypotheses > 100) return fail("filter.reported_hypotheses must be in [1, 100]");
  return true;
}

HypothesisFilter::HypothesisFilter(const FilterOptions& filter, const PsmBuilderOptions& builder, const LikelihoodOptions& likelihood)
    : options_(filter), builder_(builder), likelihood_(likelihood) {
  hypotheses_.push_back(Hypothesis{});
}

int HypothesisFilter::alternatives() const {
  int n = 0;
  for (const Slot& s : slots_) n += static_cast<int>(s.members.size()) + 1;
  return n;
}

namespace {

// Whether s lies in one of the intervals, at least margin inside its ends.
bool InsideBy(const std::vector<Interval>& intervals, double s, double margin) {
  for (const Interval& in : intervals)
    if (s >= in.lo + margin && s <= in.hi - margin) return true;
  return false;
}

// A cluster's evidence on the map, less margin at each end of each interval.
std::vector<Segment2> EvidencePieces(const LineCluster& c, double margin) {
  std::vector<Segment2> pieces;
  for (const Interval& in : c.support)
    if (in.length() > 2 * margin) pieces.push_back({c.PointAt(in.lo + margin), c.PointAt(in.hi - margin)});
  return pieces;
}

// A cluster's entry in a table of nats, 0 when it has none yet.
double NatsOf(const std::map<int, double>& table, int cluster) {
  const auto it = table.find(cluster);
  return it == table.end() ? 0.0 : it->second;
}

bool SameSlot(const LineCluster& a, const LineCluster& b, const FilterOptions& o, double cos_slot_angle) {
  if (a.support.empty() || b.support.empty()) return false;
  if (a.free_normal.dot(b.free_normal) < cos_slot_angle) return false;
  const double a_lo = a.support.front().lo, a_hi = a.support.back().hi;
  const double b0 = a.Coordinate(b.PointAt(b.support.front().lo)), b1 = a.Coordinate(b.PointAt(b.support.back().hi));
  const double b_lo = std::min(b0, b1), b_hi = std::max(b0, b1);
  const double overlap = std::min(a_hi, b_hi) - std::max(a_lo, b_lo);
  if (overlap < std::min(o.slot_overlap, 0.5 * std::min(a_hi - a_lo, b_hi - b_lo))) return false;
  const double mid = 0.5 * (std::max(a_lo, b_lo) + std::min(a_hi, b_hi));
  return std::abs(b.Distance(a.PointAt(mid))) <= o.slot_offset;
}

// Whether two members are alternatives of one wall (either way round).
bool Competes(const LineCluster& a, const LineCluster& b, const FilterOptions& o) {
  const double c = std::cos(o.slot_angle);
  return SameSlot(a, b, o, c) || SameSlot(b, a, o, c);
}

// The axis-aligned box of a cluster's evidence.
struct Box {
  Vec2 lo, hi;
};
Box EvidenceBox(const LineCluster& c) {
  const Vec2 p = c.PointAt(c.support.front().lo), q = c.PointAt(c.support.back().hi);
  return {p.cwiseMin(q), p.cwiseMax(q)};
}

// Every pair (i, j), i < j, of clusters whose evidence boxes come within
// `pad` of each other (a sweep). Members of a slot overlap along
// their lines and lie within slot_offset of each other there (measured to
// the other's line, whose nearest point lies within slot_offset *
// sin(slot_angle) of its evidence), so a pad of slot_offset + 1 m misses no
// pair.
template <typename Visit>
void ForNearPairs(const std::vector<const LineCluster*>& clusters, double pad, Visit visit) {
  std::vector<Box> boxes;
  boxes.reserve(clusters.size());
  for (const LineCluster* c : clusters) boxes.push_back(EvidenceBox(*c));
  // Sweep along the axis the boxes spread most along (a corridor's length).
  Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
  for (const Box& b : boxes) lo = lo.cwiseMin(b.lo), hi = hi.cwiseMax(b.hi);
  const int u = (hi - lo).x() >= (hi - lo).y() ? 0 : 1, v = 1 - u;
  std::vector<std::size_t> order(clusters.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return boxes[a].lo[u] < boxes[b].lo[u]; });
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const Box& a = boxes[order[oi]];
    for (std::size_t oj = oi + 1; oj < order.size() && boxes[order[oj]].lo[u] <= a.hi[u] + pad; ++oj) {
      const Box& b = boxes[order[oj]];
      if (b.lo[v] > a.hi[v] + pad || a.lo[v] > b.hi[v] + pad) continue;
      visit(std::min(order[oi], order[oj]), std::max(order[oi], order[oj]));
    }
  }
}

// How far (m) b's line lies beyond a's, away from free space, at their overlap.
double Beyond(const LineCluster& a, const LineCluster& b) {
  const double s = 0.5 * (b.support.front().lo + b.support.back().hi);
  return -a.Distance(b.PointAt(s));
}

}  // namespace

void HypothesisFilter::Regroup(const BoundaryMap& map, const Vec2& camera) {
  std::vector<const LineCluster*> eligible;  // every weighed cluster
  for (const LineCluster& c : map.clusters())
    if (c.frames >= FramesNeeded(options_.min_evidence_frames) && !c.support.empty()) eligible.push_back(&c);
  // Connected components of the slot relation (union-find over indices).
  std::vector<std::size_t> parent(eligible.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double cos_slot_angle = std::cos(options_.slot_angle);
  ForNearPairs(eligible, options_.slot_offset + 1.0, [&](std::size_t i, std::size_t j) {
    if (SameSlot(*eligible[i], *eligible[j], options_, cos_slot_angle)) parent[find(i)] = find(j);
  });
  // Slots in the order of their first member (eligible is sorted by id).
  std::map<std::size_t, std::size_t> slot_of_root;
  std::vector<Slot> groups;
  for (std::size_t i = 0; i < eligible.size(); ++i) {
    const auto [it, added] = slot_of_root.emplace(find(i), groups.size());
    if (added) groups.emplace_back();
    groups[it->second].members.push_back(eligible[i]);
  }
  slots_.clear();
  for (Slot& slot : groups) {
    std::sort(slot.members.begin(), slot.members.end(), [](const LineCluster* a, const LineCluster* b) { return a->id < b->id; });
    // The preferred member: the foot of the wall by the geometry.
    std::size_t best = 0;
    for (std::size_t k = 1; k < slot.members.size(); ++k) {
      const double beyond = Beyond(*slot.members[best], *slot.members[k]);
      const bool prefer = std::abs(beyond) < options_.baseboard_gap ? beyond < 0 : beyond > 0;
      if (prefer) best = k;
    }
    slot.preferred = static_cast<int>(best);
    for (const LineCluster* m : slot.members) {
      const Box b = EvidenceBox(*m);
      slot.member_near.push_back((camera.cwiseMax(b.lo).cwiseMin(b.hi) - camera).norm() <= options_.context_radius);
      slot.near = slot.near || slot.member_near.back();
    }
    slots_.push_back(std::move(slot));
  }
}

double HypothesisFilter::Prior(const Slot& slot, std::size_t member) const {
  const LineCluster& m = *slot.members[member];
  const bool is_short = m.supported_length() < options_.short_length;
  return options_.wall_log_prior + (is_short ? options_.short_log_prior : 0.0) + (Untested(m.id) ? options_.untested_log_prior : 0.0) +
         (static_cast<int>(member) == slot.preferred ? options_.foot_log_prior : 0.0) +
         (2 * m.alike_observations > m.observations ? options_.alike_log_prior : 0.0) + BandTopPrior(m);
}

double HypothesisFilter::BandTopPrior(const LineCluster& m) const {
  return 2 * m.band_top_observations > m.observations ? options_.band_top_log_prior : 0.0;
}

bool HypothesisFilter::Untested(int cluster) const {
  if (options_.untested_frames <= 0) return false;
  const auto it = tested_.find(cluster);
  return it != tested_.end() && it->second.weighed >= options_.untested_frames && it->second.moved == 0;
}

bool HypothesisFilter::Eligible(const LineCluster& m) const {
  return m.frames >= FramesNeeded(options_.min_cluster_frames) && m.supported_length() >= options_.min_cluster_length;
}

int HypothesisFilter::FramesNeeded(int wanted) const { return options_.pick_from_start ? std::min(wanted, steps_) : wanted; }

bool HypothesisFilter::Hidden(const LineCluster& m) const { return std::binary_search(hidden_.begin(), hidden_.end(), m.id); }
bool HypothesisFilter::IsFloorLine(int cluster) const { return std::binary_search(floor_lines_.begin(), floor_lines_.end(), cluster); }

bool HypothesisFilter::Pickable(const LineCluster& m) const { return Eligible(m) && !Hidden(m); }

double HypothesisFilter::Score(const Slot& s, std::size_t member) const { return Prior(s, member) + Evidence(s.members[member]->id); }

HypothesisFilter::SlotChoice HypothesisFilter::BestMember(const Slot& s) const {
  SlotChoice best{-1, -std::numeric_limits<double>::infinity()};
  double wall = 0.0;  // "no wall"
  for (std::size_t k = 0; k < s.members.size(); ++k) {
    if (!Pickable(*s.members[k])) continue;
    const double score = Score(s, k);
    wall = std::max(wall, score - BandTopPrior(*s.members[k]));
    if (score > best.score) best = {static_cast<int>(k), score};
  }
  if (!(wall > 0.0)) return {};
  return best;
}

bool HypothesisFilter::Equivalent(const Slot& s, const SlotChoice& choice, std::size_t member) const {
  if (!(options_.equivalent_sigmas > 0) || choice.best < 0 || static_cast<int>(member) == choice.best) return false;
  const LineCluster& best = *s.members[static_cast<std::size_t>(choice.best)];
  const LineCluster& m = *s.members[member];
  if (!Pickable(m) || Score(s, member) < choice.score - options_.equivalent_margin) return false;
  const double within = options_.equivalent_sigmas * (best.EndSigma() + m.EndSigma());
  return std::abs(best.Distance(m.PointAt(m.support.front().lo))) <= within && std::abs(best.Distance(m.PointAt(m.support.back().hi))) <= within;
}

int HypothesisFilter::Representative(const Slot& s, const SlotChoice& choice) const {
  if (choice.best < 0) return choice.best;
  int out = choice.best;
  double sigma = s.members[static_cast<std::size_t>(choice.best)]->EndSigma() / options_.equivalent_precision;  // to beat
  for (std::size_t k = 0; k < s.members.size(); ++k)
    if (const double e = s.members[k]->EndSigma(); e < sigma && Equivalent(s, choice, k)) out = static_cast<int>(k), sigma = e;
  return out;
}

std::vector<int> HypothesisFilter::Picks() const {
  std::vector<int> picks;
  for (const Slot& s : slots_) picks.push_back(Representative(s, BestMember(s)));
  return picks;
}

std::vector<int> HypothesisFilter::NearPicks() const {
  std::vector<int> picks = Picks();
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (!slots_[i].near) picks[i] = -1;
  return picks;
}

double HypothesisFilter::Evidence(int cluster) const { return NatsOf(evidence_, cluster); }
double HypothesisFilter::Beside(int cluster) const { return NatsOf(beside_, cluster); }

std::vector<std::vector<int>> HypothesisFilter::Extras(const std::vector<int>& picks) const {
  std::vector<std::vector<int>> extras(slots_.size());
  if (!options_.extra_walls) return extras;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (picks[i] < 0) continue;
    const Slot& s = slots_[i];
    std::vector<std::pair<double, int>> order;
    for (std::size_t k = 0; k < s.members.size(); ++k) {
      if (static_cast<int>(k) == picks[i] || !Pickable(*s.members[k])) continue;
      const double b = Beside(s.members[k]->id);
      if (b > options_.extra_min_evidence) order.emplace_back(-b, static_cast<int>(k));
    }
    std::sort(order.begin(), order.end());
    std::vector<const LineCluster*> taken{s.members[static_cast<std::size_t>(picks[i])]};
    for (const auto& [neg, k] : order) {
      const LineCluster* m = s.members[static_cast<std::size_t>(k)];
      if (std::any_of(taken.begin(), taken.end(), [&](const LineCluster* t) { return Competes(*t, *m, options_); })) continue;
      taken.push_back(m);
      extras[i].push_back(k);
    }
  }
  return extras;
}

std::vector<int> HypothesisFilter::WallsWith(const std::vector<int>& picks, const std::vector<std::vector<int>>& extras, int except) const {
  std::vector<int> walls = WallsOf(picks);
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (static_cast<int>(i) != except && picks[i] >= 0)
      for (int k : extras[i]) walls.push_back(slots_[i].members[static_cast<std::size_t>(k)]->id);
  std::sort(walls.begin(), walls.end());
  return walls;
}

std::vector<int> HypothesisFilter::WallsOf(const std::vector<int>& picks) const {
  std::vector<int> walls;
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (picks[i] >= 0) walls.push_back(slots_[i].members[static_cast<std::size_t>(picks[i])]->id);
  std::sort(walls.begin(), walls.end());
  return walls;
}

void HypothesisFilter::Step(const BoundaryMap& map, const std::vector<std::pair<int, int>>& merges, const PinholeIntrinsics& K,
                            const TrackPairs& pairs, const Vec2& camera_now) {
  // 1. Evidence, and evidence beside the MAP, follow merged clusters (the
  // stronger of the two is kept).
  for (const auto& [from, into] : merges)
    for (std::map<int, double>* table : {&evidence_, &beside_}) {
      const auto it = table->find(from);
      if (it == table->end()) continue;
      const double a = it->second;
      table->erase(it);
      auto [jt, inserted] = table->emplace(into, a);
      if (!inserted && std::abs(a) > std::abs(jt->second)) jt->second = a;
    }
  // A merged cluster was tested where either was.
  for (const auto& [from, into] : merges)
    if (const auto it = tested_.find(from); it != tested_.end()) {
      const Tested from_tested = it->second;
      tested_.erase(it);
      Tested& t = tested_[into];
      t = {std::max(t.weighed, from_tested.weighed), t.moved + from_tested.moved};
    }
  ++steps_;
  // 2. Slots from the eligible clusters, and what the others hide.
  Regroup(map, camera_now);
  AlternativeCache cache(map, builder_, K, pairs, likelihood_, refuted_);
  FindHidden(map, cache);
  // 3. Each near slot's alternatives against the MAP of the other near ones.
  if (!pairs.pairs.empty()) {
    const std::vector<int> picks = NearPicks();
    const std::vector<std::vector<int>> extras = Extras(picks);
    const std::vector<int> full = WallsWith(picks, extras, -1);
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
      if (!slot.near) continue;
      // Each near member's tracks: those whose map ray (up to where it
      // meets the ground) crosses it. Only they can tell it from no wall.
      std::vector<std::size_t> members;
      std::vector<std::vector<std::size_t>> relevant;
      for (std::size_t k = 0; k < slot.members.size(); ++k) {
        if (!slot.member_near[k]) continue;
        const LineCluster* m = slot.members[k];
        const Segment2 extent{m->PointAt(m->support.front().lo - pad), m->PointAt(m->support.back().hi + pad)};
        std::vector<std::size_t> crossing;
        for (std::size_t t = 0; t < pairs.pairs.size(); ++t)
          if (rays[t])
            if (const auto hit = RaySegmentHit(camera, rays[t]->dir, extent); hit && *hit <= rays[t]->reach) crossing.push_back(t);
        ++tested_[m->id].weighed;
        if (crossing.empty()) continue;
        members.push_back(k);
        relevant.push_back(std::move(crossing));
      }
      if (members.empty()) continue;
      std::vector<int> alt = picks;
      alt[i] = -1;
      const std::vector<int> none = WallsWith(alt, extras, static_cast<int>(i));
      for (std::size_t j = 0; j < members.size(); ++j) {
        alt[i] = static_cast<int>(members[j]);
        const double with = cache.LogLikelihood(WallsWith(alt, extras, static_cast<int>(i)), relevant[j]);
        const double nats = likelihood_.tempering * (with - cache.LogLikelihood(none, relevant[j]));
        const int id = slot.members[members[j]]->id;
        evidence_[id] += nats;
        if (nats != 0) ++tested_[id].moved;
      }
      // Beside the MAP: the pick, and each member that does not compete
      // directly with it, weighed with the MAP's other walls in place.
      if (!options_.extra_walls || picks[i] < 0) continue;
      const LineCluster& pick = *slot.members[static_cast<std::size_t>(picks[i])];
      for (std::size_t j = 0; j < members.size(); ++j) {
        const LineCluster& m = *slot.members[members[j]];
        if (static_cast<int>(members[j]) != picks[i] && Competes(pick, m, options_)) continue;
        std::vector<int> with = full, without = full;
        const auto at = std::lower_bound(full.begin(), full.end(), m.id);
        if (at != full.end() && *at == m.id)
          without.erase(without.begin() + (at - full.begin()));
        else
          with.insert(with.begin() + (at - full.begin()), m.id);
        beside_[m.id] += likelihood_.tempering * (cache.LogLikelihood(with, relevant[j]) - cache.LogLikelihood(without, relevant[j]));
      }
    }
  }
  Report(map, cache);
}

void HypothesisFilter::FindHidden(const BoundaryMap& map, AlternativeCache& cache) {
  // Near members are tested again; the others keep their last verdict.
  std::vector<int> kept, kept_floor;
  Refutations kept_refuted;
  for (const Slot& slot : slots_)
    for (std::size_t k = 0; k < slot.members.size(); ++k) {
      if (slot.member_near[k]) continue;
      const int id = slot.members[k]->id;
      if (Hidden(*slot.members[k])) kept.push_back(id);
      if (IsFloorLine(id)) kept_floor.push_back(id);
      if (const auto it = refuted_.find(id); it != refuted_.end()) kept_refuted.emplace(id, it->second);
    }
  std::sort(kept.begin(), kept.end());
  hidden_ = std::move(kept);
  refuted_ = std::move(kept_refuted);
  const std::vector<int> picks = NearPicks();
  const std::vector<std::vector<int>> extras = Extras(picks);
  // The near MAP without each slot: what could hide its members, or be seen past them.
  std::vector<std::vector<int>> context_walls(slots_.size());
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (!slots_[i].near) continue;
    std::vector<int> others = picks;
    others[i] = -1;
    context_walls[i] = WallsWith(others, extras, static_cast<int>(i));
  }
  // The floor lines near the camera: members seen through as last tested
  // that the tracks refute as walls.
  std::vector<std::pair<std::size_t, int>> floor_lines;  // (slot, cluster id)
  if (options_.floor_lines)
    for (std::size_t i = 0; i < slots_.size(); ++i)
      for (std::size_t k = 0; k < slots_[i].members.size(); ++k) {
        const LineCluster& c = *slots_[i].members[k];
        if (slots_[i].member_near[k] && Eligible(c) && IsFloorLine(c.id) && Evidence(c.id) < -options_.floor_line_evidence)
          floor_lines.emplace_back(i, c.id);
      }
  // 1. What was seen through, before any PSM is built (they leave it out).
  std::vector<int> seen_through;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (!slots_[i].near) continue;
    std::vector<int> floor_of_others;
    for (const auto& [slot, id] : floor_lines)
      if (slot != i) floor_of_others.push_back(id);
    for (std::size_t k = 0; k < slots_[i].members.size(); ++k) {
      const LineCluster* m = slots_[i].members[k];
      if (!slots_[i].member_near[k] || m->sightings.empty()) continue;
      std::vector<Interval> cut = SeenThrough(map, *m, context_walls[i], floor_of_others);
      if (cut.empty()) continue;
      double left = 0;
      for (const Interval& in : Subtract(m->support, cut)) left += in.length();
      const bool much_seen_through = left < (1.0 - options_.seen_through_fraction) * m->supported_length();
      if (left < options_.min_cluster_length || (much_seen_through && !(Evidence(m->id) > options_.seen_through_keep_evidence)))
        seen_through.push_back(m->id);
      else
        refuted_.emplace(m->id, std::move(cut));
    }
  }
  floor_lines_ = std::move(kept_floor);
  floor_lines_.insert(floor_lines_.end(), seen_through.begin(), seen_through.end());
  std::sort(floor_lines_.begin(), floor_lines_.end());
  // 2. What the near MAP of the others hides.
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (!slots_[i].near) continue;
    const Psm& context = cache.PsmOf(context_walls[i]);
    const PsmRayCaster& caster = cache.CasterOf(context_walls[i]);
    for (std::size_t k = 0; k < slots_[i].members.size(); ++k) {
      const LineCluster* m = slots_[i].members[k];
      if (!slots_[i].member_near[k] || m->sightings.empty()) continue;
      if (std::find(seen_through.begin(), seen_through.end(), m->id) != seen_through.end()) {
        hidden_.push_back(m->id);
        continue;
      }
      // A sighting is hidden when nothing of what was seen lay in front of
      // the walls of the context and some of it behind them (at 10%, 30%,
      // ..., 90% of its length; on a wall means within occlusion_margin of
      // it): a texture line of a nearer wall, back-projected beyond it, or
      // one rising from the wall's foot (a door's edge), which starts on
      // the wall. A line seen partly in front of the wall is no texture of
      // it (a side wall seen past a floor line across the corridor, whose
      // far half lies beyond the line).
      enum class At { kFront, kOn, kBehind };
      int hidden = 0;
      for (const Sighting& s : m->sightings) {
        auto where = [&](double t) {
          const Vec2 ray = s.seen.a + t * (s.seen.b - s.seen.a) - s.camera;
          const double dist = ray.norm();
          if (dist < 1e-6) return At::kFront;
          const auto hit = caster.Cast(s.camera, ray / dist, 1e-6);
          // Only a wall the tracks support at least as well can hide it: a
          // weak wall in front must not hide a strong one.
          if (!hit || hit->t > dist + options_.occlusion_margin ||
              Evidence(context.walls[static_cast<std::size_t>(hit->wall)].id) < Evidence(m->id))
            return At::kFront;
          return hit->t < dist - options_.occlusion_margin ? At::kBehind : At::kOn;
        };
        bool front = false, behind = false;
        for (double t : {0.5, 0.1, 0.9, 0.3, 0.7}) {
          const At at = where(t);
          front = front || at == At::kFront;
          behind = behind || at == At::kBehind;
        }
        if (!front && behind) ++hidden;
      }
      if (hidden > options_.hidden_fraction * static_cast<double>(m->sightings.size())) hidden_.push_back(m->id);
    }
  }
  std::sort(hidden_.begin(), hidden_.end());
}

std::vector<Interval> HypothesisFilter::SeenThrough(const BoundaryMap& map, const LineCluster& m, const std::vector<int>& walls,
                                                    const std::vector<int>& floor_lines) const {
  if (options_.seen_through_sightings <= 0) return {};
  // m's evidence, less a margin at each end (a far wall seen past m's end).
  const std::vector<Segment2> pieces = EvidencePieces(m, options_.seen_through_margin);
  if (pieces.empty()) return {};
  // The box of the pieces: a sighting whose sight lines' box misses it crosses none.
  Vec2 lo = pieces.front().a, hi = pieces.front().a;
  for (const Segment2& piece : pieces) lo = lo.cwiseMin(piece.a).cwiseMin(piece.b), hi = hi.cwiseMax(piece.a).cwiseMax(piece.b);
  const double evidence = Evidence(m.id);
  // The lines whose sightings are sight lines through free space.
  struct Seen {
    const LineCluster* line;
    bool floor;
  };
  std::vector<Seen> seen;
  for (int id : walls) {
    const LineCluster* w = map.Find(id);
    // Strictly more: between a wall and a line behind it that the tracks
    // weigh alike, the nearer stays (the hidden test's tie goes to it).
    if (w && w->id != m.id && Evidence(id) > evidence) seen.push_back({w, false});
  }
  const std::size_t walls_seen = seen.size();
  // A floor line parallel to m may be m's own texture, back-projected behind it.
  const double cos_corner = std::cos(builder_.min_corner_angle);
  for (int id : floor_lines)
    if (const LineCluster* f = map.Find(id); f && f->id != m.id && std::abs(f->direction().dot(m.direction())) < cos_corner)
      seen.push_back({f, true});
  // The other walls' evidence, when a floor line is weighed: a floor line
  // seen only behind it is no floor seen (a nearer wall's texture,
  // back-projected past it).
  std::vector<Segment2> others;
  if (seen.size() > walls_seen)
    for (int id : walls)
      if (const LineCluster* w = map.Find(id); w && w->id != m.id)
        for (const Segment2& piece : EvidencePieces(*w, 0.0)) others.push_back(piece);
  auto behind_others = [&](const Vec2& camera, const Vec2& dir, double dist) {
    for (const Segment2& piece : others)
      if (const auto t = RaySegmentHit(camera, dir, piece); t && *t < dist - options_.occlusion_margin) return true;
    return false;
  };
  // Where sight lines crossed m's evidence (along m), and by which sighting.
  struct Crossing {
    double at;  // along m
    int sighting;
    double reach;  // how far past it the stretch reaches
    bool operator<(const Crossing& o) const { return at < o.at; }
  };
  std::vector<Crossing> crossings;
  int sighting = 0;
  for (const auto& [line, floor] : seen)
    for (const Sighting& s : line->sightings) {
      ++sighting;
      const Vec2 s_lo = s.camera.cwiseMin(s.seen.a).cwiseMin(s.seen.b), s_hi = s.camera.cwiseMax(s.seen.a).cwiseMax(s.seen.b);
      if ((s_lo.array() > hi.array()).any() || (lo.array() > s_hi.array()).any()) continue;
      // The sight lines to the middle and both ends of what was seen.
      for (const Vec2& target : {s.seen.midpoint(), s.seen.a, s.seen.b}) {
        const Vec2 ray = target - s.camera;
        const double dist = ray.norm();
        if (dist < 1e-6) continue;
        // A floor line must have been seen behind m's line by the margin
        // (across it, not along the sight line: a floor joint's end at a
        // wall's foot, seen at a grazing angle, lies farther along it),
        // and well inside m's evidence (a joint continuing a wall's foot
        // past its end grazes the end of the wall across).
        if (floor && !(m.Distance(target) < -options_.occlusion_margin)) continue;
        const double before = floor ? dist : dist - options_.occlusion_margin;
        for (const Segment2& piece : pieces) {
          const auto t = RaySegmentHit(s.camera, ray / dist, piece);
          if (!t || !(*t < before)) continue;
          const double at = m.Coordinate(s.camera + *t * ray / dist);
          if (floor && (!InsideBy(m.support, at, options_.floor_line_margin) || behind_others(s.camera, ray / dist, dist))) continue;
          crossings.push_back({at, sighting, floor ? options_.floor_line_width : options_.seen_through_width});
        }
      }
    }
  std::sort(crossings.begin(), crossings.end());
  // Stretches of crossings, each kept when enough sightings crossed it.
  const double w = options_.seen_through_width;
  std::vector<Interval> out;
  for (std::size_t a = 0; a < crossings.size();) {
    std::size_t b = a + 1;
    while (b < crossings.size() && crossings[b].at - crossings[b - 1].at <= 2 * w) ++b;
    std::vector<int> by;
    Interval stretch{crossings[a].at, crossings[a].at};
    for (std::size_t k = a; k < b; ++k) {
      by.push_back(crossings[k].sighting);
      stretch.lo = std::min(stretch.lo, crossings[k].at - crossings[k].reach);
      stretch.hi = std::max(stretch.hi, crossings[k].at + crossings[k].reach);
    }
    std::sort(by.begin(), by.end());
    if (std::unique(by.begin(), by.end()) - by.begin() >= options_.seen_through_sightings) out.push_back(stretch);
    a = b;
  }
  return out;
}

void HypothesisFilter::Report(const BoundaryMap& map, AlternativeCache& cache) {
  const std::vector<int> picks = Picks();
  // A pick drawn by a better measured equivalent scores as the best member
  // it stands for: they are one hypothesis.
  std::vector<SlotChoice> choices;
  for (const Slot& s : slots_) choices.push_back(BestMember(s));
  extras_ = Extras(picks);
  double extra_score = 0;
  for (std::size_t i = 0; i < slots_.size(); ++i)
    for (int k : extras_[i]) extra_score += Beside(slots_[i].members[static_cast<std::size_t>(k)]->id);
  auto score = [&](const std::vector<int>& p) {
    double s = extra_score;
    for (std::size_t i = 0; i < slots_.size(); ++i)
      if (p[i] == picks[i])
        s += choices[i].score;
      else if (p[i] >= 0)
        s += Score(slots_[i], static_cast<std::size_t>(p[i]));
    return s;
  };
  hypotheses_.clear();
  hypotheses_.push_back({WallsWith(picks, extras_, -1), score(picks), -1});
  // Rivals: each slot flipped to its runner-up alternative, outside the
  // pick's equivalents.
  std::vector<Hypothesis> rivals;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Slot& s = slots_[i];
    int runner = -2;
    double runner_score = -1e300;
    for (int k = -1; k < static_cast<int>(s.members.size()); ++k) {
      if (k == picks[i] || k == choices[i].best) continue;
      if (k >= 0 && (!Pickable(*s.members[static_cast<std::size_t>(k)]) || Equivalent(s, choices[i], static_cast<std::size_t>(k)))) continue;
      const double sc = k < 0 ? 0.0 : Score(s, static_cast<std::size_t>(k));
      if (sc > runner_score) runner_score = sc, runner = k;
    }
    if (runner == -2) continue;
    std::vector<int> p = picks;
    p[i] = runner;
    const int flipped = runner >= 0 ? s.members[static_cast<std::size_t>(runner)]->id : s.members[static_cast<std::size_t>(picks[i])]->id;
    rivals.push_back({WallsWith(p, extras_, static_cast<int>(i)), score(p), flipped});
  }
  std::sort(rivals.begin(), rivals.end(), [](const Hypothesis& a, const Hypothesis& b) {
    if (a.log_posterior != b.log_posterior) return a.log_posterior > b.log_posterior;
    return a.flipped_cluster < b.flipped_cluster;
  });
  for (const Hypothesis& h : rivals) {
    if (static_cast<int>(hypotheses_.size()) >= options_.reported_hypotheses) break;
    hypotheses_.push_back(h);
  }
  // The cache holds the MAP's PSM as the hypotheses were weighed; it is
  // built again only where a wall borrows its baseboard's evidence.
  const std::vector<int>& map_walls = hypotheses_.front().walls;
  const BorrowedEvidence borrowed = options_.borrow_baseboard ? BaseboardEvidence(map_walls) : BorrowedEvidence{};
  best_psm_ = borrowed.empty() ? cache.PsmOf(map_walls) : BuildPsm(map, map_walls, builder_, refuted_, borrowed);
}

BorrowedEvidence HypothesisFilter::BaseboardEvidence(const std::vector<int>& walls) const {
  BorrowedEvidence out;
  for (const Slot& slot : slots_)
    for (const LineCluster* w : slot.members) {
      if (!std::binary_search(walls.begin(), walls.end(), w->id)) continue;
      const double w_lo = w->support.front().lo, w_hi = w->support.back().hi;
      std::vector<Interval> borrowed;
      // Where the sight line from `camera` to `p` crosses w's line before
      // reaching p, as a coordinate along w.
      auto onto_w = [&](const Vec2& camera, const Vec2& p) -> std::optional<double> {
        const Vec2 ray = p - camera;
        if (ray.squaredNorm() < 1e-12) return std::nullopt;
        const std::optional<Vec2> q = Intersect(Line2::Through(camera, p), w->line());
        if (!q) return std::nullopt;
        const double t = (*q - camera).dot(ray) / ray.squaredNorm();
        if (!(t >= 0 && t <= 1.0)) return std::nullopt;
        return w->Coordinate(*q);
      };
      for (const LineCluster* b : slot.members) {
        if (b == w) continue;
        const double beyond = Beyond(*w, *b);
        if (!(beyond > 0 && beyond <= options_.baseboard_gap)) continue;
        // Its texture: the floor behind a wall is hidden, so a line behind
        // it along at least half of it is no floor.
        double overlap = 0;
        for (const Interval& in : b->support) {
          const double lo = w->Coordinate(b->PointAt(in.lo)), hi = w->Coordinate(b->PointAt(in.hi));
          for (const Interval& own : w->support) overlap += std::max(0.0, std::min(hi, own.hi) - std::max(lo, own.lo));
        }
        if (overlap < 0.5 * w->supported_length()) continue;
        // What each sighting of it saw, carried along the sight lines onto
        // w's line (a baseboard's top back-projects beyond its foot along
        // the ray through it), past w's end away from the camera (past the
        // near end, the foot under a seen top was below the image).
        for (const Sighting& s : b->sightings) {
          const std::optional<double> at_a = onto_w(s.camera, s.seen.a), at_b = onto_w(s.camera, s.seen.b);
          if (!at_a || !at_b) continue;
          const double lo = std::min(*at_a, *at_b), hi = std::max(*at_a, *at_b);
          if (w->Coordinate(s.camera) < 0.5 * (w_lo + w_hi)) {
            if (hi > w_hi && lo <= w_hi) AddInterval(&borrowed, {w_hi, hi}, 0.0);
          } else if (lo < w_lo && hi >= w_lo) {
            AddInterval(&borrowed, {lo, w_lo}, 0.0);
          }
        }
      }
      if (!borrowed.empty()) out.emplace(w->id, std::move(borrowed));
    }
  return out;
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
      v.picked = picks[i] == static_cast<int>(k) ||
                 (i < extras_.size() && std::find(extras_[i].begin(), extras_[i].end(), static_cast<int>(k)) != extras_[i].end());
      v.prior = Prior(s, k);
      v.evidence = Evidence(m.id);
      v.beside = Beside(m.id);
      out.push_back(v);
    }
  }
  return out;
}

Psm HypothesisFilter::HypothesisSet(const BoundaryMap& map) const {
  Psm set;
  for (const Slot& s : slots_)
    for (std::size_t k = 0; k < s.members.size(); ++k)
      if (s.member_near[k] && Pickable(*s.members[k]))
        for (Wall& w : BuildPsm(map, {s.members[k]->id}, builder_, refuted_).walls) set.walls.push_back(std::move(w));
  std::sort(set.walls.begin(), set.walls.end(), [](const Wall& a, const Wall& b) { return a.id < b.id; });
  return set;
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
