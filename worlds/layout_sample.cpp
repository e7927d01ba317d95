// SampleSpec: layout specs drawn from a seed (Stream::kLayout) within the
// ranges documented in docs/worlds.md, "Sampled parameters".
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "engine/core/error.h"
#include "engine/core/random.h"
#include "worlds/generate.h"
#include "worlds/layout_geometry.h"
#include "worlds/spec_builder.h"
#include "worlds/layout_ranges.h"

namespace hallway {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class Builder : public SpecBuilder {
 public:
  Builder(Rng& rng, const SampleRanges& ranges) : rng_(rng), ranges_(ranges) {}
  double Width() { return Draw(ranges_.width); }
  double ArmLength() { return Draw(ranges_.arm_length); }
  double Draw(const std::array<double, 2>& range) { return rng_.Uniform(range[0], range[1]); }
  double AngleDeg(const std::array<double, 2>& range) { return Draw(range) * kDeg; }
  // A junction angle: exactly 90 degrees with right_angle_probability (no
  // draw when it is 0, so the default stream is unchanged), else from range.
  double JunctionAngle(const std::array<double, 2>& range) {
    if (ranges_.right_angle_probability > 0 && rng_.Bernoulli(ranges_.right_angle_probability)) return std::numbers::pi / 2;
    return AngleDeg(range);
  }
  const SampleRanges& ranges() const { return ranges_; }
  Rng& rng() { return rng_; }

 private:
  Rng& rng_;
  const SampleRanges& ranges_;
};

void SampleCorridor(Builder& b, double heading, const std::array<double, 2>& length) {
  const int a = b.Node(Vec2::Zero());
  b.Arm(a, heading, b.rng().Uniform(length[0], length[1]), b.Width());
}

void SampleL(Builder& b, double h) {
  const int c = b.Node(Vec2::Zero());
  const double gap = b.JunctionAngle(b.ranges().l_angle_deg);
  b.Arm(c, h, b.ArmLength(), b.Width());
  b.Arm(c, h + gap, b.ArmLength(), b.Width());
}

void SampleT(Builder& b, double h) {
  const int c = b.Node(Vec2::Zero());
  const double w = b.Width();  // one width for the straight-through corridor
  b.Arm(c, h, b.ArmLength(), w);
  b.Arm(c, h + std::numbers::pi, b.ArmLength(), w);
  b.Arm(c, h + b.JunctionAngle(b.ranges().t_stem_angle_deg), b.ArmLength(), b.Width());
}

void SamplePlus(Builder& b, double h) {
  const int c = b.Node(Vec2::Zero());
  const double crossing = b.JunctionAngle(b.ranges().plus_crossing_deg);
  const double w1 = b.Width(), w2 = b.Width();
  b.Arm(c, h, b.ArmLength(), w1);
  b.Arm(c, h + crossing, b.ArmLength(), w2);
  b.Arm(c, h + std::numbers::pi, b.ArmLength(), w1);
  b.Arm(c, h + std::numbers::pi + crossing, b.ArmLength(), w2);
}

void SampleY(Builder& b, double h) {
  const int c = b.Node(Vec2::Zero());
  double g1 = 0, g2 = 0;
  const std::array<double, 2>& range = b.ranges().y_gap_deg;
  for (int i = 0; i < 1000; ++i) {
    g1 = b.AngleDeg(range);
    g2 = b.AngleDeg(range);
    const double g3 = 2 * std::numbers::pi - g1 - g2;
    if (g3 >= range[0] * kDeg && g3 <= range[1] * kDeg) break;
  }
  b.Arm(c, h, b.ArmLength(), b.Width());
  b.Arm(c, h + g1, b.ArmLength(), b.Width());
  b.Arm(c, h + g1 + g2, b.ArmLength(), b.Width());
}

// A sheared 2 x 3 lattice of junctions (one or two loops), with dead-end
// stubs that turn its nodes into T, plus, L and Y junctions.
void SampleNetwork(Builder& b, double h) {
  constexpr int kRows = 2, kCols = 3;
  Rng& rng = b.rng();
  const double beta = b.AngleDeg(b.ranges().network_shear_deg);
  const Vec2 va = b.Draw(b.ranges().network_spacing) * UnitVector(h);
  const Vec2 vb = b.Draw(b.ranges().network_spacing) * UnitVector(h + beta);
  std::array<double, kRows> row_width{};
  std::array<double, kCols> col_width{};
  for (double& w : row_width) w = b.Width();
  for (double& w : col_width) w = b.Width();
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) b.Node(c * va + r * vb);
  auto id = [&](int r, int c) { return r * kCols + c; };
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c + 1 < kCols; ++c) b.Edge(id(r, c), id(r, c + 1), row_width[static_cast<std::size_t>(r)]);
  const int removed = rng.Bernoulli(0.5) ? static_cast<int>(rng.UniformInt(0, kCols - 1)) : -1;
  for (int c = 0; c < kCols; ++c)
    if (c != removed) b.Edge(id(0, c), id(1, c), col_width[static_cast<std::size_t>(c)]);
  const double stub_lo = b.ranges().stub_length[0], stub_hi = b.ranges().stub_length[1];
  const double a_angle = h, b_angle = h + beta;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      const bool has_vertical = c != removed;
      const bool horizontal_end = c == 0 || c == kCols - 1;
      const double out_b = r == 0 ? b_angle + std::numbers::pi : b_angle;  // away from the other row
      const double out_a = c == 0 ? a_angle + std::numbers::pi : a_angle;  // away from the other columns
      const double len = rng.Uniform(stub_lo, stub_hi);
      const std::size_t rw = static_cast<std::size_t>(r), cw = static_cast<std::size_t>(c);
      if (!horizontal_end) {
        // Middle of a row: straight through; without its vertical it needs a
        // stem (T); with it, sometimes a fourth arm (plus).
        if (!has_vertical || rng.Bernoulli(0.35)) b.Arm(id(r, c), out_b, len, col_width[cw]);
        continue;
      }
      if (!has_vertical) {
        // The end of a row: a dead end, or with probability 1/2 a turn away
        // from the other row (L).
        if (rng.Bernoulli(0.5)) b.Arm(id(r, c), out_b, len, col_width[cw]);
        continue;
      }
      // A corner: stays an L, or continues a line (T), or forks (Y).
      switch (rng.UniformInt(0, 2)) {
        case 0: break;
        case 1:
          if (rng.Bernoulli(0.5)) b.Arm(id(r, c), out_a, len, row_width[rw]);
          else b.Arm(id(r, c), out_b, len, col_width[cw]);
          break;
        default: {
          const Vec2 bisector = UnitVector(out_a) + UnitVector(out_b);
          b.Arm(id(r, c), std::atan2(bisector.y(), bisector.x()), len, b.Width());
        }
      }
    }
}

// A jog: two T junctions on opposite sides of a through corridor whose
// mouths meet (the stems' centres one stem width apart).
void SampleJog(Builder& b, double h) {
  const double w = b.Width(), ws = b.Width();
  const Vec2 u = UnitVector(h), n = Perp(u);
  const int t0 = b.Node(Vec2::Zero()), t1 = b.Node(ws * u);
  b.Edge(t0, t1, w);
  b.Arm(t0, h + std::numbers::pi, b.ArmLength(), w);
  b.Arm(t1, h, b.ArmLength(), w);
  b.Arm(t0, std::atan2(n.y(), n.x()), b.ArmLength(), ws);
  b.Arm(t1, std::atan2(-n.y(), -n.x()), b.ArmLength(), ws);
}

// Two L turns joined by a connector just longer than the corridor is wide:
// a Z (the far arm turns back the other way) or a U (the same way).
void SampleConnectedTurns(Builder& b, double h) {
  const double w = b.Width(), w_far = b.Width();
  const double connector = std::max(w, w_far) + b.Draw({0.5, 4.0});
  const bool zig = b.rng().Bernoulli(0.5);
  const int l0 = b.Node(Vec2::Zero()), l1 = b.Node(connector * UnitVector(h + std::numbers::pi / 2));
  b.Edge(l0, l1, w);
  b.Arm(l0, h + std::numbers::pi, b.ArmLength(), w);
  b.Arm(l1, zig ? h : h + std::numbers::pi, b.ArmLength(), w_far);
}

WorldSpec SampleOnce(std::string_view layout, std::uint64_t seed, Rng rng, const SampleRanges& ranges) {
  Builder b(rng, ranges);
  b.spec.layout = std::string(layout);
  b.spec.seed = seed;
  b.spec.ceiling_height = b.Draw(ranges.ceiling_height);
  const double heading = rng.Uniform(-std::numbers::pi, std::numbers::pi);
  const int network_shape = layout == "network" && ranges.network_shapes ? static_cast<int>(rng.UniformInt(0, 2)) : 0;
  if (layout == "corridor") SampleCorridor(b, heading, ranges.corridor_length);
  else if (layout == "deadend") SampleCorridor(b, heading, ranges.dead_end_length);
  else if (layout == "L") SampleL(b, heading);
  else if (layout == "T") SampleT(b, heading);
  else if (layout == "plus") SamplePlus(b, heading);
  else if (layout == "Y") SampleY(b, heading);
  else if (network_shape == 1) SampleJog(b, heading);
  else if (network_shape == 2) SampleConnectedTurns(b, heading);
  else SampleNetwork(b, heading);
  for (std::size_t i = 0; i < b.spec.graph.nodes.size(); ++i) b.spec.graph.nodes[i].kind = InferNodeKind(b.spec.graph, i);
  return b.spec;
}

}  // namespace

WorldSpec SampleSpec(std::string_view layout, std::uint64_t seed) { return SampleSpec(layout, seed, kDefaultRanges); }

WorldSpec SampleSpec(std::string_view layout, std::uint64_t seed, const SampleRanges& ranges) {
  bool known = false;
  std::string list;
  for (std::string_view k : kLayoutKinds) {
    known = known || k == layout;
    list += (list.empty() ? "" : ", ") + std::string(k);
  }
  if (!known) ThrowInputError("layout", "must be one of " + list + " (got " + Quoted(std::string(layout)) + ")");
  const Rng root(seed, Stream::kLayout);
  // Draws that break a rule (rare: stubs too close) are redrawn from the
  // next sub-stream, so the result is still a pure function of the seed.
  for (std::uint64_t attempt = 0; attempt < 100; ++attempt) {
    try {
      WorldSpec spec = SampleOnce(layout, seed, root.Fork(attempt), ranges);
      (void)ComputeLayoutGeometry(spec);
      return spec;
    } catch (const InputError&) {
    }
  }
  HALLWAY_CHECK(false) << "SampleSpec(" << layout << ", " << seed << "): no valid spec in 100 draws";
  return {};
}

}  // namespace hallway
