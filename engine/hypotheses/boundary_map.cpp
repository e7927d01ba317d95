#include "engine/hypotheses/boundary_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hallway {

bool BoundaryMapOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(association_angle > 0 && association_angle < 0.5)) return fail("boundary_map.association_angle must be in (0, 0.5) rad");
  if (!(association_offset > 0 && std::isfinite(association_offset))) return fail("boundary_map.association_offset must be > 0");
  if (!(association_px >= 0 && std::isfinite(association_px))) return fail("boundary_map.association_px must be >= 0");
  if (!(vertical_join_px >= 0 && std::isfinite(vertical_join_px))) return fail("boundary_map.vertical_join_px must be >= 0");
  if (!(jump_join_px >= 0 && std::isfinite(jump_join_px))) return fail("boundary_map.jump_join_px must be >= 0");
  if (!(jump_ratio > 0 && std::isfinite(jump_ratio))) return fail("boundary_map.jump_ratio must be > 0");
  if (!(join_gap >= 0 && std::isfinite(join_gap))) return fail("boundary_map.join_gap must be >= 0");
  if (!(merge_angle > 0 && merge_angle < 0.5)) return fail("boundary_map.merge_angle must be in (0, 0.5) rad");
  if (!(merge_offset > 0 && std::isfinite(merge_offset))) return fail("boundary_map.merge_offset must be > 0");
  return true;
}

std::span<const EndSighting> LineCluster::EndsNear(double s, double reach) const {
  const auto lo = std::lower_bound(ends.begin(), ends.end(), s - reach, [](const EndSighting& x, double v) { return x.s < v; });
  const auto hi = std::upper_bound(lo, ends.end(), s + reach, [](double v, const EndSighting& x) { return v < x.s; });
  return {lo, hi};
}

double LineCluster::EndSigma() const { return sw > 0 ? 2.0 / std::sqrt(sw) : std::numeric_limits<double>::infinity(); }

double LineCluster::supported_length() const {
  double sum = 0;
  for (const Interval& i : support) sum += i.length();
  return sum;
}

void AddInterval(std::vector<Interval>* intervals, Interval in, double gap) {
  std::vector<Interval> out;
  out.reserve(intervals->size() + 1);
  for (const Interval& i : *intervals) {
    if (i.hi + gap < in.lo || in.hi + gap < i.lo) {
      out.push_back(i);
    } else {
      in.lo = std::min(in.lo, i.lo);
      in.hi = std::max(in.hi, i.hi);
    }
  }
  out.push_back(in);
  std::sort(out.begin(), out.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  *intervals = std::move(out);
}

std::vector<Interval> Subtract(const std::vector<Interval>& from, const std::vector<Interval>& cut) {
  std::vector<Interval> out;
  for (Interval in : from) {
    for (const Interval& c : cut) {
      if (c.hi <= in.lo || c.lo >= in.hi) continue;
      if (c.lo > in.lo) out.push_back({in.lo, c.lo});
      in.lo = c.hi;
      if (in.lo >= in.hi) break;
    }
    if (in.lo < in.hi) out.push_back(in);
  }
  return out;
}

BoundaryMap::BoundaryMap(const BoundaryMapOptions& options) : options_(options) {}

const LineCluster* BoundaryMap::Find(int id) const {
  const auto it = std::lower_bound(clusters_.begin(), clusters_.end(), id, [](const LineCluster& c, int i) { return c.id < i; });
  return it != clusters_.end() && it->id == id ? &*it : nullptr;
}

namespace {

// Weight of a candidate: its length over the variance of its depth (a
// row's depth error grows with the square of the distance).
double CandidateWeight(const BoundaryCandidate& cand) {
  const double sigma = std::max(0.01, cand.metres_per_pixel);
  return cand.map.length() / (sigma * sigma);
}

}  // namespace

namespace {

// Inserts e into ends sorted by s, after those of equal s (arrival order).
void AddEnd(std::vector<EndSighting>* ends, const EndSighting& e) {
  const auto at = std::upper_bound(ends->begin(), ends->end(), e.s, [](double s, const EndSighting& x) { return s < x.s; });
  ends->insert(at, e);
}

// Whether a vertical edge of the frame rises from image point uv.
bool VerticalRisesAt(const FrameBoundaries& f, const Vec2& uv, double join) {
  for (const VerticalEdge& v : f.verticals)
    if ((v.image.b - uv).norm() <= join) return true;
  return false;
}

// Whether a farther boundary comes out from behind the vertical edge that
// would rise from image point uv, the end of `self` at map point end: an
// end of another candidate of the frame in about the same image column
// (within join pixels), above uv, and farther from the camera on the map by
// more than ratio of the end's range. A nearer wall's end seen against a
// farther one.
bool FartherBoundaryBehind(const FrameBoundaries& f, const BoundaryCandidate& self, const Vec2& uv, const Vec2& end, double join, double ratio) {
  if (!(join > 0)) return false;
  const double beyond = (end - f.camera).norm() * (1 + ratio);
  auto behind = [&](const Vec2& other_uv, const Vec2& other_end) {
    return std::abs(other_uv.x() - uv.x()) <= join && other_uv.y() < uv.y() && (other_end - f.camera).norm() > beyond;
  };
  for (const BoundaryCandidate& other : f.candidates)
    if (&other != &self && (behind(other.image.a, other.map.a) || behind(other.image.b, other.map.b))) return true;
  return false;
}

}  // namespace

void BoundaryMap::AddToCluster(LineCluster& c, const BoundaryCandidate& cand, const FrameBoundaries& frame_evidence, int frame, double weight,
                               double vertical_join, double jump_join) {
  const Vec2& camera = frame_evidence.camera;
  // Points along the candidate: ends and middle, each carrying a third.
  const Vec2 pts[3] = {cand.map.a, cand.map.midpoint(), cand.map.b};
  for (const Vec2& p0 : pts) {
    const Vec2 p = p0 - c.origin;
    const double w = weight / 3.0;
    c.sw += w;
    c.sx += w * p.x();
    c.sy += w * p.y();
    c.sxx += w * p.x() * p.x();
    c.sxy += w * p.x() * p.y();
    c.syy += w * p.y() * p.y();
  }
  Refit(c);
  const double sa = c.Coordinate(cand.map.a), sb = c.Coordinate(cand.map.b);
  AddInterval(&c.support, {std::min(sa, sb), std::max(sa, sb)}, options_.join_gap);
  // Ends seen inside the image. The candidate runs a -> b along direction()
  // (both have free space on the right), so a is its first end.
  auto at_edge = [&](const Vec2& uv, const Vec2& end) {
    return VerticalRisesAt(frame_evidence, uv, vertical_join) ||
           FartherBoundaryBehind(frame_evidence, cand, uv, end, jump_join, options_.jump_ratio);
  };
  if (cand.end_inside[0]) AddEnd(&c.ends, {sa, false, at_edge(cand.image.a, cand.map.a), camera, frame});
  if (cand.end_inside[1]) AddEnd(&c.ends, {sb, true, at_edge(cand.image.b, cand.map.b), camera, frame});
  c.sightings.push_back({camera, cand.map});
  if (c.sightings.size() > LineCluster::kSightings) c.sightings.erase(c.sightings.begin());
  ++c.observations;
  if (cand.sides_alike) ++c.alike_observations;
  if (cand.band_top) ++c.band_top_observations;
  if (c.last_frame != frame) {
    ++c.frames;
    c.last_frame = frame;
  }
}

void BoundaryMap::Refit(LineCluster& c) const {
  if (c.sw <= 0) return;
  const double mx = c.sx / c.sw, my = c.sy / c.sw;
  const double cxx = c.sxx / c.sw - mx * mx, cxy = c.sxy / c.sw - mx * my, cyy = c.syy / c.sw - my * my;
  // The line's direction is the principal axis of the scatter.
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  Vec2 dir = UnitVector(angle);
  Vec2 n = -Perp(dir);  // a normal; pick the one on the free side
  if (n.dot(c.free_normal) < 0) n = -n;
  if (cxx + cyy <= 1e-12) n = c.free_normal;  // a single point: keep the normal
  const Vec2 mean = c.origin + Vec2(mx, my);
  // Re-express the support in the new direction's coordinates: move by the
  // change of coordinate of the cluster's mean point.
  const double s_old = c.Coordinate(mean);
  c.free_normal = n;
  c.offset = n.dot(mean);
  const double s_new = c.Coordinate(mean);
  const double shift = s_new - s_old;
  if (std::abs(shift) > 0) {
    for (Interval& i : c.support) i.lo += shift, i.hi += shift;
    for (EndSighting& e : c.ends) e.s += shift;
  }
}

std::vector<std::pair<int, int>> BoundaryMap::Add(int frame, const FrameBoundaries& boundaries, double image_scale) {
  // The clusters by the angle of their free normal, as they were before this
  // frame, so that a candidate is compared only with clusters of its
  // direction; those changed this frame are compared as they are now.
  std::vector<std::pair<double, std::size_t>> by_angle;
  by_angle.reserve(clusters_.size());
  for (std::size_t i = 0; i < clusters_.size(); ++i)
    by_angle.emplace_back(std::atan2(clusters_[i].free_normal.y(), clusters_[i].free_normal.x()), i);
  std::sort(by_angle.begin(), by_angle.end());
  std::vector<bool> changed(clusters_.size(), false);
  std::vector<std::size_t> changed_list;
  const double cos_angle = std::cos(options_.association_angle);
  constexpr double kPi = std::numbers::pi;
  const double window = options_.association_angle + 1e-6;  // the exact test is the dot product below
  for (const BoundaryCandidate& cand : boundaries.candidates) {
    const Vec2 d = (cand.map.b - cand.map.a).normalized();
    const Vec2 n_free = -Perp(d);
    const double tol = options_.association_offset + options_.association_px * cand.metres_per_pixel;
    std::size_t best = clusters_.size();
    double best_cost = 1e300;
    auto consider = [&](std::size_t i) {
      const LineCluster& c = clusters_[i];
      if (c.free_normal.dot(n_free) < cos_angle) return;
      const double da = std::abs(c.Distance(cand.map.a)), db = std::abs(c.Distance(cand.map.b));
      if (da > tol || db > tol) return;
      const double cost = da + db;
      // The first of equal costs in id order, as a scan by id would find.
      if (cost < best_cost || (cost == best_cost && c.id < clusters_[best].id)) best_cost = cost, best = i;
    };
    auto scan = [&](double lo, double hi) {
      for (auto it = std::lower_bound(by_angle.begin(), by_angle.end(), std::make_pair(lo, std::size_t{0}));
           it != by_angle.end() && it->first <= hi; ++it)
        if (!changed[it->second]) consider(it->second);
    };
    const double angle = std::atan2(n_free.y(), n_free.x());
    scan(angle - window, angle + window);
    if (angle - window < -kPi) scan(angle - window + 2 * kPi, kPi);
    if (angle + window > kPi) scan(-kPi, angle + window - 2 * kPi);
    for (std::size_t i : changed_list) consider(i);
    const double w = CandidateWeight(cand);
    if (best == clusters_.size()) {
      LineCluster c;
      c.id = next_id_++;
      c.origin = cand.map.midpoint();
      c.free_normal = n_free;
      c.offset = n_free.dot(cand.map.a);
      c.first_frame = frame;
      clusters_.push_back(c);
      changed.push_back(false);
    }
    if (!changed[best]) changed[best] = true, changed_list.push_back(best);
    AddToCluster(clusters_[best], cand, boundaries, frame, w, options_.vertical_join_px * image_scale, options_.jump_join_px * image_scale);
    dirty_.push_back(clusters_[best].id);
  }
  std::sort(dirty_.begin(), dirty_.end());
  dirty_.erase(std::unique(dirty_.begin(), dirty_.end()), dirty_.end());
  return MergeClusters();
}

std::vector<std::pair<int, int>> BoundaryMap::MergeClusters() {
  std::vector<std::pair<int, int>> merged;
  std::vector<int> grown;  // dirty for the next pass
  const double cos_angle = std::cos(options_.merge_angle);
  auto is_dirty = [&](int id) { return std::binary_search(dirty_.begin(), dirty_.end(), id); };
  // The index of the first dirty cluster at or after index j.
  auto next_dirty = [&](std::size_t j) {
    if (j >= clusters_.size()) return j;
    for (auto d = std::lower_bound(dirty_.begin(), dirty_.end(), clusters_[j].id); d != dirty_.end(); ++d)
      if (const LineCluster* c = Find(*d)) return static_cast<std::size_t>(c - clusters_.data());
    return clusters_.size();
  };
  for (std::size_t i = 0; i < clusters_.size(); ++i) {
    bool a_dirty = is_dirty(clusters_[i].id);
    for (std::size_t j = i + 1; j < clusters_.size();) {
      if (!a_dirty && (j = next_dirty(j)) >= clusters_.size()) break;
      LineCluster& a = clusters_[i];
      LineCluster& b = clusters_[j];
      bool same = a.free_normal.dot(b.free_normal) >= cos_angle && !a.support.empty() && !b.support.empty();
      if (same) {
        // b's evidence, in a's coordinates, must lie on a's line and overlap or touch a's.
        const Vec2 b0 = b.PointAt(b.support.front().lo), b1 = b.PointAt(b.support.back().hi);
        same = std::abs(a.Distance(b0)) <= options_.merge_offset && std::abs(a.Distance(b1)) <= options_.merge_offset;
        if (same) {
          const double lo = std::min(a.Coordinate(b0), a.Coordinate(b1)), hi = std::max(a.Coordinate(b0), a.Coordinate(b1));
          same = !(hi + options_.join_gap < a.support.front().lo || a.support.back().hi + options_.join_gap < lo);
        }
      }
      if (!same) {
        ++j;
        continue;
      }
      // Fold b's sums into a (both relative to their origins).
      const Vec2 shift = b.origin - a.origin;
      a.sxx += b.sxx + 2 * shift.x() * b.sx + shift.x() * shift.x() * b.sw;
      a.sxy += b.sxy + shift.x() * b.sy + shift.y() * b.sx + shift.x() * shift.y() * b.sw;
      a.syy += b.syy + 2 * shift.y() * b.sy + shift.y() * shift.y() * b.sw;
      a.sx += b.sx + shift.x() * b.sw;
      a.sy += b.sy + shift.y() * b.sw;
      a.sw += b.sw;
      std::vector<Interval> b_support;
      std::vector<EndSighting> b_ends = b.ends;
      for (const Interval& in : b.support) {
        const double s0 = a.Coordinate(b.PointAt(in.lo)), s1 = a.Coordinate(b.PointAt(in.hi));
        b_support.push_back({std::min(s0, s1), std::max(s0, s1)});
      }
      for (EndSighting& e : b_ends) e.s = a.Coordinate(b.PointAt(e.s));
      for (const Interval& in : b_support) AddInterval(&a.support, in, options_.join_gap);
      for (const EndSighting& e : b_ends) AddEnd(&a.ends, e);
      a.sightings.insert(a.sightings.end(), b.sightings.begin(), b.sightings.end());
      while (a.sightings.size() > LineCluster::kSightings) a.sightings.erase(a.sightings.begin());
      Refit(a);
      a.observations += b.observations;
      a.alike_observations += b.alike_observations;
      a.band_top_observations += b.band_top_observations;
      a.frames = std::max(a.frames, b.frames);
      a.first_frame = std::min(a.first_frame, b.first_frame);
      a.last_frame = std::max(a.last_frame, b.last_frame);
      merged.emplace_back(b.id, a.id);
      grown.push_back(a.id);
      a_dirty = true;  // its later pairs see its new state
      clusters_.erase(clusters_.begin() + static_cast<std::ptrdiff_t>(j));
    }
  }
  std::sort(grown.begin(), grown.end());
  grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
  dirty_ = std::move(grown);
  return merged;
}

}  // namespace hallway
