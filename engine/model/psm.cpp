#include "engine/model/psm.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <limits>
#include <sstream>

#include "engine/core/error.h"

namespace hallway {

const Wall* Psm::FindWall(int id) const {
  for (const Wall& w : walls)
    if (w.id == id) return &w;
  return nullptr;
}

std::size_t Psm::SegmentCount() const {
  std::size_t n = 0;
  for (const Wall& w : walls) n += w.segments.size();
  return n;
}

namespace {

bool Finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace

std::optional<std::string> ValidatePsm(const Psm& psm, const PsmValidationOptions& options) {
  std::set<int> ids;
  for (std::size_t i = 0; i < psm.walls.size(); ++i) {
    const Wall& w = psm.walls[i];
    const std::string wp = "walls[" + std::to_string(i) + "]";
    if (!ids.insert(w.id).second) return wp + ".id: duplicate wall id " + std::to_string(w.id);
    if (!std::isfinite(w.line.alpha) || !(w.line.alpha > -std::numbers::pi / 2) || w.line.alpha > std::numbers::pi / 2 + 1e-12)
      return wp + ".alpha: must be in (-pi/2, pi/2] (got " + FormatNumber(w.line.alpha) + ")";
    if (!std::isfinite(w.line.d)) return wp + ".d: must be finite";
    if (w.segments.empty()) return wp + ".segments: a wall needs at least one segment";
    double prev_end = -std::numeric_limits<double>::infinity();
    double sense = 0.0;  // +1 or -1: the way segments run along line.direction()
    for (std::size_t j = 0; j < w.segments.size(); ++j) {
      const WallSegment& s = w.segments[j];
      const std::string sp = wp + ".segments[" + std::to_string(j) + "]";
      for (int k = 0; k < 2; ++k) {
        const Endpoint& e = k == 0 ? s.first : s.second;
        const std::string ep = sp + "[" + std::to_string(k) + "]";
        if (!Finite(e.p)) return ep + ": coordinates must be finite";
        const double off = std::abs(w.line.SignedDistance(e.p));
        if (off > options.on_line_tolerance) return ep + ": " + FormatNumber(off) + " m off the wall line";
      }
      const double a = w.line.Coordinate(s.first.p), b = w.line.Coordinate(s.second.p);
      if (std::abs(b - a) < options.min_length) return sp + ": segment shorter than " + FormatNumber(options.min_length) + " m";
      const double this_sense = b > a ? 1.0 : -1.0;
      if (sense == 0.0) sense = this_sense;
      if (this_sense != sense) return sp + ": runs the opposite way to segment 0 (free space must be on one side of a wall)";
      const double lo = sense * a;
      if (lo < prev_end + options.min_length)
        return sp + ": overlaps or is out of order with the previous segment (segments must be sorted and disjoint)";
      prev_end = sense * b;
    }
  }
  return std::nullopt;
}

Wall MakeWall(int id, std::vector<WallSegment> segments) {
  HALLWAY_CHECK(!segments.empty()) << "MakeWall needs segments";
  std::vector<Vec2> points;
  Vec2 mean_dir = Vec2::Zero();
  for (const WallSegment& s : segments) {
    points.push_back(s.first.p);
    points.push_back(s.second.p);
    mean_dir += s.second.p - s.first.p;
  }
  Line2 line = *Line2::Fit(points);
  for (WallSegment& s : segments) {
    s.first.p = line.PointAt(line.Coordinate(s.first.p));
    s.second.p = line.PointAt(line.Coordinate(s.second.p));
  }
  const double sense = line.direction().dot(mean_dir) >= 0 ? 1.0 : -1.0;
  std::sort(segments.begin(), segments.end(), [&](const WallSegment& x, const WallSegment& y) {
    return sense * line.Coordinate(x.first.p) < sense * line.Coordinate(y.first.p);
  });
  return Wall{id, line, std::move(segments)};
}

Psm Transform(const Psm& psm, const Rigid2& T_new_old) {
  Psm out;
  for (const Wall& w : psm.walls) {
    Wall t = w;
    for (WallSegment& s : t.segments) {
      s.first.p = T_new_old * s.first.p;
      s.second.p = T_new_old * s.second.p;
    }
    const Vec2 n = UnitVector(w.line.alpha + T_new_old.theta);
    t.line = Line2::FromNormal(w.line.alpha + T_new_old.theta, w.line.d + n.dot(T_new_old.position()));
    out.walls.push_back(std::move(t));
  }
  return out;
}

Psm MirrorY(const Psm& psm) {
  Psm out;
  for (const Wall& w : psm.walls) {
    Wall m = w;
    // n = (cos a, sin a) -> (cos a, -sin a): the line with angle -a, same d.
    m.line = Line2::FromNormal(-w.line.alpha, w.line.d);
    for (WallSegment& s : m.segments) {
      const Endpoint a{{s.second.p.x(), -s.second.p.y()}, s.second.type};
      const Endpoint b{{s.first.p.x(), -s.first.p.y()}, s.first.type};
      s = {a, b};
    }
    std::reverse(m.segments.begin(), m.segments.end());
    out.walls.push_back(std::move(m));
  }
  return out;
}

const char* ToString(EndpointType type) {
  switch (type) {
    case EndpointType::kDihedral: return "dihedral";
    case EndpointType::kOccluding: return "occluding";
    case EndpointType::kIndefinite: return "indefinite";
  }
  return "?";
}

std::optional<EndpointType> EndpointTypeFromString(std::string_view name) {
  if (name == "dihedral") return EndpointType::kDihedral;
  if (name == "occluding") return EndpointType::kOccluding;
  if (name == "indefinite") return EndpointType::kIndefinite;
  return std::nullopt;
}

}  // namespace hallway
