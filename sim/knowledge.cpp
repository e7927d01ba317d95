#include "sim/knowledge.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace hallway {

bool KnowledgeOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(std::isfinite(endpoint_snap) && endpoint_snap >= 0)) return fail("endpoint_snap must be finite and >= 0");
  if (!(std::isfinite(merge_gap) && merge_gap >= 1e-6)) return fail("merge_gap must be finite and >= 1e-6");
  if (!(std::isfinite(min_length) && min_length >= 1e-6)) return fail("min_length must be finite and >= 1e-6");
  return true;
}

KnowledgeAccumulator::KnowledgeAccumulator(const Psm& truth, const KnowledgeOptions& options)
    : truth_(truth), options_(options), observed_(truth_.items.size()), behind_(truth_.items.size(), {false, false}) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("knowledge", why);
}

void KnowledgeAccumulator::Add(const std::vector<ObservedPiece>& pieces) {
  for (const ObservedPiece& p : pieces) {
    HALLWAY_CHECK(p.item >= 0 && static_cast<std::size_t>(p.item) < observed_.size()) << "bad piece item " << p.item;
    const std::size_t k = static_cast<std::size_t>(p.item);
    const double len = truth_.items[k].length;
    if (p.s0 <= options_.endpoint_snap && p.behind[0]) behind_[k][0] = true;
    if (p.s1 >= len - options_.endpoint_snap && p.behind[1]) behind_[k][1] = true;
    std::vector<Interval>& v = observed_[k];
    Interval in{std::clamp(p.s0, 0.0, len), std::clamp(p.s1, 0.0, len)};
    if (in.lo <= options_.endpoint_snap) in.lo = 0.0;
    if (in.hi >= len - options_.endpoint_snap) in.hi = len;
    // Insert and merge.
    std::vector<Interval> merged;
    bool placed = false;
    for (const Interval& e : v) {
      if (e.hi + options_.merge_gap < in.lo) {
        merged.push_back(e);
      } else if (in.hi + options_.merge_gap < e.lo) {
        if (!placed) merged.push_back(in), placed = true;
        merged.push_back(e);
      } else {
        in.lo = std::min(in.lo, e.lo);
        in.hi = std::max(in.hi, e.hi);
      }
    }
    if (!placed) merged.push_back(in);
    std::sort(merged.begin(), merged.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
    v = std::move(merged);
  }
}

void KnowledgeAccumulator::Observe(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const VisibilityOptions& visibility) {
  Add(ObserveFrame(truth_, K, T_world_camera, visibility));
}

bool KnowledgeAccumulator::Reaches(std::size_t item, int end) const {
  const std::vector<Interval>& v = observed_[item];
  if (v.empty()) return false;
  const double len = truth_.items[item].length;
  const Interval& in = end == 0 ? v.front() : v.back();
  if (in.hi - in.lo < options_.min_length) return false;
  return end == 0 ? in.lo <= 0.0 : in.hi >= len;
}

EndpointType KnowledgeAccumulator::TypeAt(std::size_t item, int end, double s) const {
  const auto& it = truth_.items[item];
  const bool at_end = end == 0 ? s <= 0.0 : s >= it.length;
  if (!at_end) return EndpointType::kIndefinite;
  switch (it.type[end]) {
    case EndpointType::kDihedral: {
      const int partner = it.partner[end];
      if (partner >= 0 && Reaches(static_cast<std::size_t>(partner), it.partner_end[end])) return EndpointType::kDihedral;
      return behind_[item][static_cast<std::size_t>(end)] ? EndpointType::kOccluding : EndpointType::kIndefinite;
    }
    case EndpointType::kOccluding: return EndpointType::kOccluding;
    case EndpointType::kIndefinite: return EndpointType::kIndefinite;
  }
  return EndpointType::kIndefinite;
}

Psm KnowledgeAccumulator::KnowledgePsm() const {
  Psm out;
  const Psm& truth = truth_.psm();
  for (std::size_t w = 0; w < truth.walls.size(); ++w) {
    Wall wall;
    wall.id = truth.walls[w].id;
    wall.line = truth.walls[w].line;
    for (std::size_t k = 0; k < truth_.items.size(); ++k) {
      const auto& it = truth_.items[k];
      if (it.wall != w) continue;
      const Vec2 dir = (it.seg.b - it.seg.a) / it.length;
      for (const Interval& in : observed_[k]) {
        if (in.hi - in.lo < options_.min_length) continue;
        WallSegment s;
        s.first.p = in.lo <= 0.0 ? it.seg.a : Vec2(it.seg.a + in.lo * dir);
        s.second.p = in.hi >= it.length ? it.seg.b : Vec2(it.seg.a + in.hi * dir);
        // Points on the truth line exactly (the segment's ends already are).
        s.first.p = wall.line.PointAt(wall.line.Coordinate(s.first.p));
        s.second.p = wall.line.PointAt(wall.line.Coordinate(s.second.p));
        s.first.type = TypeAt(k, 0, in.lo);
        s.second.type = TypeAt(k, 1, in.hi);
        wall.segments.push_back(s);
      }
    }
    if (!wall.segments.empty()) out.walls.push_back(std::move(wall));
  }
  // The knowledge Psm goes on to ExtractAos and into truth files: one that
  // breaks the model's invariants is a bug here, never passed on.
  const std::optional<std::string> invalid = ValidatePsm(out);
  HALLWAY_CHECK(!invalid) << "knowledge Psm: " << *invalid;
  return out;
}

double KnowledgeAccumulator::ObservedLength() const {
  double sum = 0.0;
  for (const auto& v : observed_)
    for (const Interval& in : v) sum += in.hi - in.lo;
  return sum;
}

int KnowledgeAccumulator::ObservedWallCount() const { return static_cast<int>(KnowledgePsm().walls.size()); }

}  // namespace hallway
