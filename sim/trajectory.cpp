#include "sim/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/core/error.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

constexpr double kDs = 0.01;      // metres between dense samples
constexpr double kDtheta = 0.01;  // radians between dense samples of a spin

bool Fail(std::string* why, const std::string& m) {
  if (why) *why = m;
  return false;
}

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

// A translational sample: pose, distance from the previous one, speed limit.
struct Sample {
  Pose2 pose;
  double ds = 0.0;
  double vmax = 0.0;
  int leg = 0;
};

class Builder {
 public:
  explicit Builder(const TrajectoryOptions& o) : o_(o) {}

  void Start(const Pose2& p, int leg) {
    run_.push_back({p, 0.0, 0.0, leg});
  }
  // Straight line from the current position to b.
  void Line(const Vec2& b, int leg) {
    const Pose2 cur = Current();
    const Vec2 a = cur.position();
    const double len = (b - a).norm();
    if (len < 1e-9) return;
    const double theta = std::atan2(b.y() - a.y(), b.x() - a.x());
    const int n = std::max(1, static_cast<int>(std::ceil(len / kDs)));
    for (int i = 1; i <= n; ++i) {
      const Vec2 p = a + (b - a) * (static_cast<double>(i) / n);
      run_.push_back({{p.x(), p.y(), theta}, len / n, o_.speed, leg});
    }
  }
  // Arc around `centre` of radius r, sweeping `sweep` (signed) from the current position.
  void Arc(const Vec2& centre, double r, double sweep, int leg) {
    const Vec2 a = Current().position();
    const double phi0 = std::atan2(a.y() - centre.y(), a.x() - centre.x());
    const double len = std::abs(sweep) * r;
    const int n = std::max(1, static_cast<int>(std::ceil(len / kDs)));
    const double vmax = std::min(o_.speed, o_.turn_rate * r);
    const double turn = sweep > 0 ? std::numbers::pi / 2 : -std::numbers::pi / 2;
    for (int i = 1; i <= n; ++i) {
      const double phi = phi0 + sweep * (static_cast<double>(i) / n);
      const Vec2 p = centre + r * UnitVector(phi);
      run_.push_back({{p.x(), p.y(), WrapAngle(phi + turn)}, len / n, vmax, leg});
    }
  }
  // Rotation in place to heading `theta_to` (turning by `dtheta`, signed).
  void Spin(double dtheta, int leg) {
    FlushRun();
    const Pose2 p = Current();
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(dtheta) / kDtheta)));
    const double dt = std::abs(dtheta) / n / o_.turn_rate;
    double t = out_.back().t;
    for (int i = 1; i <= n; ++i) {
      t += dt;
      out_.push_back({t, {p.x, p.y, WrapAngle(p.theta + dtheta * i / n)}, leg});
    }
    run_.push_back({out_.back().pose, 0.0, 0.0, leg});
  }
  std::vector<TimedPose> Finish() {
    FlushRun();
    return std::move(out_);
  }
  Pose2 Current() const { return run_.empty() ? out_.back().pose : run_.back().pose; }

 private:
  // Time-parameterises the pending run: at rest at both ends, speed limited
  // by vmax and by the acceleration bound (forward and backward passes).
  void FlushRun() {
    if (run_.empty()) return;
    const std::size_t n = run_.size();
    std::vector<double> v(n, 0.0);
    // A step's speed limit binds both of its ends (entering an arc slows down before it).
    std::vector<double> vmax(n);
    for (std::size_t i = 0; i < n; ++i) vmax[i] = i + 1 < n ? std::min(run_[i].vmax, run_[i + 1].vmax) : run_[i].vmax;
    for (std::size_t i = 1; i < n; ++i) v[i] = std::min(vmax[i], std::sqrt(v[i - 1] * v[i - 1] + 2 * o_.acceleration * run_[i].ds));
    v[n - 1] = 0.0;
    for (std::size_t i = n - 1; i-- > 0;) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2 * o_.acceleration * run_[i + 1].ds));
    v[0] = 0.0;
    double t = out_.empty() ? 0.0 : out_.back().t;
    const bool first_ever = out_.empty();
    for (std::size_t i = 0; i < n; ++i) {
      if (i == 0) {
        if (first_ever) out_.push_back({t, run_[0].pose, run_[0].leg});
        continue;
      }
      const double vsum = v[i - 1] + v[i];
      // Two zero speeds in a row only happen for a zero-length step.
      t += vsum > 0 ? 2.0 * run_[i].ds / vsum : std::sqrt(2.0 * run_[i].ds / o_.acceleration);
      out_.push_back({t, run_[i].pose, run_[i].leg});
    }
    run_.clear();
  }

  const TrajectoryOptions& o_;
  std::vector<Sample> run_;
  std::vector<TimedPose> out_;
};

double SignedAngle(const Vec2& a, const Vec2& b) { return std::atan2(Cross(a, b), a.dot(b)); }

const GraphNode& NodeOf(const LayoutGraph& graph, int id) {
  for (const GraphNode& n : graph.nodes)
    if (n.id == id) return n;
  HALLWAY_CHECK(false) << "node " << id << " not in graph (route not validated)";
  return graph.nodes.front();
}

// Smallest distance to the free space's boundary along an arc, at the
// points Builder::Arc samples (0 where one is outside).
double ArcClearance(const FloorPlan& free_space, const Vec2& start, const Vec2& centre, double r, double sweep) {
  const double phi0 = std::atan2(start.y() - centre.y(), start.x() - centre.x());
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) * r / kDs)));
  double clearance = 1e300;
  for (int i = 1; i <= n; ++i) {
    const Vec2 p = centre + r * UnitVector(phi0 + sweep * (static_cast<double>(i) / n));
    clearance = std::min(clearance, free_space.Contains(p) ? free_space.DistanceToBoundary(p) : 0.0);
  }
  return clearance;
}

// The free space of a graph alone, as the worlds build it.
FloorPlan FreeSpaceOf(const LayoutGraph& graph) {
  WorldSpec spec;
  spec.layout = "network";
  spec.graph = graph;
  return GenerateLayout(spec).free_space;
}

}  // namespace

std::string ClearanceText(double clearance, double margin) {
  // Two decimals unless they would print a clearance below the margin as
  // equal to it (0.2496 vs 0.25): then as many more as tell them apart.
  char a[32], b[32];
  for (int digits = 2; digits <= 6; ++digits) {
    std::snprintf(a, sizeof a, "%.*f", digits, clearance);
    std::snprintf(b, sizeof b, "%.*f", digits, margin);
    if (std::string(a) != b || clearance == margin) break;
  }
  return std::string(a) + " m from a wall (margin " + b + " m)";
}

bool TrajectoryOptions::IsValid(std::string* why) const {
  if (!PositiveFinite(fps) || fps > 1000) return Fail(why, "fps must be in (0, 1000]");
  if (!PositiveFinite(speed)) return Fail(why, "speed must be finite and > 0");
  if (!PositiveFinite(turn_rate)) return Fail(why, "turn_rate must be finite and > 0");
  if (!PositiveFinite(acceleration)) return Fail(why, "acceleration must be finite and > 0");
  if (!PositiveFinite(turn_radius)) return Fail(why, "turn_radius must be finite and > 0");
  if (!(std::isfinite(end_clearance) && end_clearance >= 0)) return Fail(why, "end_clearance must be finite and >= 0");
  if (!(std::isfinite(margin) && margin >= 0)) return Fail(why, "margin must be finite and >= 0");
  if (max_frames < 0) return Fail(why, "max_frames must be >= 0 (0: the whole route)");
  return true;
}

Trajectory::Trajectory(std::vector<TimedPose> dense, double fps, int max_frames) : dense_(std::move(dense)), fps_(fps) {
  HALLWAY_CHECK(!dense_.empty()) << "empty trajectory";
  const int n = static_cast<int>(std::floor(duration() * fps_ + 1e-9)) + 1;
  const int count = max_frames > 0 ? std::min(n, max_frames) : n;
  std::size_t j = 0;
  for (int k = 0; k < count; ++k) {
    const double t = k / fps_;
    while (j + 1 < dense_.size() && dense_[j + 1].t <= t) ++j;
    TimedPose f{t, PoseAt(t), dense_[j].leg};
    frames_.push_back(f);
  }
}

Pose2 Trajectory::PoseAt(double t) const {
  HALLWAY_CHECK(!dense_.empty()) << "empty trajectory";
  if (t <= dense_.front().t) return dense_.front().pose;
  if (t >= dense_.back().t) return dense_.back().pose;
  const auto it = std::upper_bound(dense_.begin(), dense_.end(), t, [](double x, const TimedPose& p) { return x < p.t; });
  const TimedPose& b = *it;
  const TimedPose& a = *(it - 1);
  const double u = (t - a.t) / (b.t - a.t);
  return {a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
          WrapAngle(a.pose.theta + u * WrapAngle(b.pose.theta - a.pose.theta))};
}

Trajectory PlanTrajectory(const LayoutGraph& graph, const Route& route, const TrajectoryOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("trajectory", why);
  ValidateRoute(route, graph);
  // A corridor narrower than twice the margin: no route keeps it.
  for (std::size_t i = 0; i + 1 < route.nodes.size(); ++i)
    for (const GraphEdge& e : graph.edges)
      if (((e.a == route.nodes[i] && e.b == route.nodes[i + 1]) || (e.b == route.nodes[i] && e.a == route.nodes[i + 1])) && e.width / 2 < options.margin) {
        char width[32];
        std::snprintf(width, sizeof width, "%.2f", e.width);
        throw NoRouteError("route " + route.ToString() + ": no route keeps the margin on leg " + std::to_string(route.nodes[i]) + " -> " +
                           std::to_string(route.nodes[i + 1]) + ": the corridor is " + width + " m wide, its centreline " +
                           ClearanceText(e.width / 2, options.margin));
      }
  std::optional<FloorPlan> free_space;  // built at the first turn
  const std::size_t k = route.nodes.size();
  // Via points: node centres, pulled back from dead ends where the robot
  // starts, stops or turns around.
  std::vector<Vec2> via(k);
  std::vector<bool> uturn(k, false);
  for (std::size_t i = 0; i < k; ++i) {
    const GraphNode& n = NodeOf(graph, route.nodes[i]);
    via[i] = n.p;
    const bool end = i == 0 || i + 1 == k;
    uturn[i] = !end && route.nodes[i - 1] == route.nodes[i + 1];
    if ((end || uturn[i]) && n.kind == NodeKind::kDeadEnd) {
      const Vec2 other = NodeOf(graph, route.nodes[i == 0 ? 1 : i - 1]).p;
      const double len = (n.p - other).norm();
      const double back = std::min(options.end_clearance, 0.45 * len);
      via[i] = n.p + (other - n.p).normalized() * back;
    }
  }
  Builder b(options);
  const Vec2 d0 = (via[1] - via[0]).normalized();
  b.Start({via[0].x(), via[0].y(), std::atan2(d0.y(), d0.x())}, 0);
  for (std::size_t i = 1; i < k; ++i) {
    const int leg = static_cast<int>(i) - 1;
    if (i + 1 == k) {
      b.Line(via[i], leg);
      break;
    }
    const Vec2 d_in = (via[i] - via[i - 1]).normalized();
    const Vec2 d_out = (via[i + 1] - via[i]).normalized();
    const double phi = SignedAngle(d_in, d_out);
    if (uturn[i] || std::abs(phi) > std::numbers::pi - 1e-3) {
      b.Line(via[i], leg);
      // Turn around towards the next leg; left (counter-clockwise) by convention.
      const double target = std::atan2(d_out.y(), d_out.x());
      double dtheta = WrapAngle(target - b.Current().theta);
      if (dtheta <= 0) dtheta += 2 * std::numbers::pi;
      if (std::abs(dtheta - 2 * std::numbers::pi) < 1e-9) dtheta = 0;
      b.Spin(dtheta, leg + 1);
      continue;
    }
    if (std::abs(phi) < 1e-6) {
      b.Line(via[i], leg);
      continue;
    }
    // Arc tangent to both legs; the tangent length may use at most half of
    // each adjacent leg so that neighbouring arcs never overlap.
    const double len_in = (via[i] - via[i - 1]).norm() * ((i - 1 == 0) ? 1.0 : 0.5);
    const double len_out = (via[i + 1] - via[i]).norm() * ((i + 1 == k - 1) ? 1.0 : 0.5);
    const double half = std::tan(std::abs(phi) / 2);
    double t = std::min({options.turn_radius * half, 0.95 * len_in, 0.95 * len_out});
    // Fit the arc to the corridor: where the turn radius would cut the
    // inner corner closer than the margin, the largest tangent length (and
    // so radius) that keeps it (bisection; the clearance grows as the arc
    // shrinks towards the junction centre).
    const auto arc_clearance = [&](double tt) {
      if (!free_space) free_space = FreeSpaceOf(graph);
      const Vec2 start = via[i] - tt * d_in;
      return ArcClearance(*free_space, start, start + (tt / half) * (phi > 0 ? Perp(d_in) : -Perp(d_in)), tt / half, phi);
    };
    // The fit aims 1 mm beyond the margin (rounding of the samples).
    const double keep = options.margin + 0.001;
    if (options.margin > 0 && arc_clearance(t) < options.margin) {
      double lo = 1e-3 * t, hi = t;
      const double best = arc_clearance(lo);
      if (best < options.margin)
        throw NoRouteError("route " + route.ToString() + ": no route keeps the margin through node " + std::to_string(route.nodes[i]) +
                           ": the tightest turn passes " + ClearanceText(best, options.margin));
      if (best >= keep)
        for (int it = 0; it < 30; ++it) {
          const double mid = 0.5 * (lo + hi);
          (arc_clearance(mid) >= keep ? lo : hi) = mid;
        }
      t = lo;
    }
    const double r = t / half;
    const Vec2 a = via[i] - t * d_in;
    const Vec2 centre = a + r * (phi > 0 ? Perp(d_in) : -Perp(d_in));
    b.Line(a, leg);
    b.Arc(centre, r, phi, leg + 1);
  }
  return Trajectory(b.Finish(), options.fps, options.max_frames);
}

std::optional<FreeSpaceViolation> FindFreeSpaceViolation(const Trajectory& trajectory, const FloorPlan& free_space, const Route& route,
                                                         double margin) {
  for (const TimedPose& s : trajectory.dense()) {
    const Vec2 p = s.pose.position();
    const bool inside = free_space.Contains(p);
    const double dist = inside ? free_space.DistanceToBoundary(p) : 0.0;
    if (inside && dist >= margin) continue;
    const std::size_t leg = static_cast<std::size_t>(s.leg);
    const int from = route.nodes[std::min(leg, route.nodes.size() - 1)];
    const int to = route.nodes[std::min(leg + 1, route.nodes.size() - 1)];
    char where[160];
    std::snprintf(where, sizeof where, "leg %d -> %d leaves free space at (%.2f, %.2f): ", from, to, p.x(), p.y());
    const std::string detail = inside ? ClearanceText(dist, margin) : "outside the free space";
    return FreeSpaceViolation{s.t, s.leg, p, inside, dist, "route " + route.ToString() + ": " + where + detail};
  }
  return std::nullopt;
}

void CheckInFreeSpace(const Trajectory& trajectory, const FloorPlan& free_space, const Route& route, double margin) {
  if (const auto v = FindFreeSpaceViolation(trajectory, free_space, route, margin)) throw InputError(v->message);
}

}  // namespace hallway
