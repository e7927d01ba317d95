#include "tools/sweep/sweep_layouts.h"

#include <cmath>
#include <numbers>

#include "engine/core/error.h"
#include "worlds/generate.h"
#include "worlds/layout_geometry.h"
#include "worlds/spec_builder.h"

namespace hallway::sweep {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class Builder : public SpecBuilder {
 public:
  Builder(const Family& f, Rng& rng) : f_(f), rng_(rng) {}
  double Draw(const Range& r) { return r.fixed() ? r.lo : rng_.Uniform(r.lo, r.hi); }
  int DrawInt(const Range& r) {
    return static_cast<int>(rng_.UniformInt(static_cast<std::int64_t>(std::lround(r.lo)), static_cast<std::int64_t>(std::lround(r.hi))));
  }
  double Width() { return Draw(f_.width); }
  double Length() { return Draw(f_.length); }
  double Angle() { return Draw(f_.angle_deg) * kDeg; }
  Rng& rng() { return rng_; }

 private:
  const Family& f_;
  Rng& rng_;
};

void SampleY(Builder& b, const Family& f, double h) {
  const int c = b.Node(Vec2::Zero());
  double g1 = 0, g2 = 0;
  for (int i = 0; i < 1000; ++i) {
    g1 = b.Angle();
    g2 = b.Angle();
    const double g3 = 2 * std::numbers::pi - g1 - g2;
    if (g3 >= f.angle_deg.lo * kDeg && g3 <= f.angle_deg.hi * kDeg) break;
  }
  b.Arm(c, h, b.Length(), b.Width());
  b.Arm(c, h + g1, b.Length(), b.Width());
  b.Arm(c, h + g1 + g2, b.Length(), b.Width());
}

// A sheared rows x cols lattice: every row a straight corridor, columns
// (verticals) each left out with probability 0.3 (every pair of rows keeps
// one), dead-end stubs outward from boundary nodes with probability 0.4, and
// a stem wherever a node would be straight-through.
void SampleNetwork(Builder& b, const Family& f, double h) {
  Rng& rng = b.rng();
  const int rows = b.DrawInt(f.rows), cols = b.DrawInt(f.cols);
  const double beta = b.Angle();
  const Vec2 va = b.Draw(f.spacing) * UnitVector(h);
  const Vec2 vb = b.Draw(f.spacing) * UnitVector(h + beta);
  std::vector<double> row_width(static_cast<std::size_t>(rows)), col_width(static_cast<std::size_t>(cols));
  for (double& w : row_width) w = b.Width();
  for (double& w : col_width) w = b.Width();
  auto id = [&](int r, int c) { return r * cols + c; };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) b.Node(c * va + r * vb);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) b.Edge(id(r, c), id(r, c + 1), row_width[static_cast<std::size_t>(r)]);
  for (int r = 0; r + 1 < rows; ++r) {
    const int keep = static_cast<int>(rng.UniformInt(0, cols - 1));
    for (int c = 0; c < cols; ++c)
      if (c == keep || !rng.Bernoulli(0.3)) b.Edge(id(r, c), id(r + 1, c), col_width[static_cast<std::size_t>(c)]);
  }
  const std::size_t lattice = b.spec.graph.nodes.size();
  for (std::size_t n = 0; n < lattice; ++n) {
    const int r = static_cast<int>(n) / cols, c = static_cast<int>(n) % cols;
    const std::vector<int> nb = b.spec.graph.Neighbours(static_cast<int>(n));
    const bool top = r == 0, bottom = r == rows - 1, left = c == 0, right = c == cols - 1;
    const double out_b = top ? h + beta + std::numbers::pi : h + beta;
    const double out_a = left ? h + std::numbers::pi : h;
    const std::size_t cw = static_cast<std::size_t>(c), rw = static_cast<std::size_t>(r);
    const double len = b.Length();
    // Straight through (two collinear arms) is no junction kind: a stem
    // outward makes it a T; inside the lattice the draw is redone.
    const bool along_row = nb.size() == 2 && std::abs(nb[0] - nb[1]) == 2 && nb[0] / cols == r && nb[1] / cols == r;
    const bool along_col = nb.size() == 2 && std::abs(nb[0] - nb[1]) == 2 * cols;
    if (along_row || along_col) {
      if (along_row && (top || bottom)) b.Arm(static_cast<int>(n), out_b, len, col_width[cw]);
      else if (along_col && (left || right)) b.Arm(static_cast<int>(n), out_a, len, row_width[rw]);
      else ThrowInputError("network", "a straight-through node inside the lattice");
      continue;
    }
    if (!(top || bottom || left || right) || nb.size() >= 4 || !rng.Bernoulli(0.4)) continue;
    if ((top || bottom) && (!(left || right) || rng.Bernoulli(0.5))) b.Arm(static_cast<int>(n), out_b, len, col_width[cw]);
    else b.Arm(static_cast<int>(n), out_a, len, row_width[rw]);
  }
}

WorldSpec SampleOnce(const Family& f, std::uint64_t seed, Rng rng) {
  Builder b(f, rng);
  b.spec.layout = f.layout;
  b.spec.seed = seed;
  b.spec.ceiling_height = b.Draw(f.ceiling_height);
  b.spec.materials.richness = b.Draw(f.richness);
  const double h = rng.Uniform(-std::numbers::pi, std::numbers::pi);
  const std::string& k = f.layout;
  if (k == "corridor" || k == "deadend") {
    b.Arm(b.Node(Vec2::Zero()), h, b.Length(), b.Width());
  } else if (k == "L") {
    const int c = b.Node(Vec2::Zero());
    const double gap = b.Angle();
    b.Arm(c, h, b.Length(), b.Width());
    b.Arm(c, h + gap, b.Length(), b.Width());
  } else if (k == "T") {
    const int c = b.Node(Vec2::Zero());
    const double w = b.Width();
    b.Arm(c, h, b.Length(), w);
    b.Arm(c, h + std::numbers::pi, b.Length(), w);
    b.Arm(c, h + b.Angle(), b.Length(), b.Width());
  } else if (k == "plus") {
    const int c = b.Node(Vec2::Zero());
    const double crossing = b.Angle();
    const double w1 = b.Width(), w2 = b.Width();
    b.Arm(c, h, b.Length(), w1);
    b.Arm(c, h + crossing, b.Length(), w2);
    b.Arm(c, h + std::numbers::pi, b.Length(), w1);
    b.Arm(c, h + std::numbers::pi + crossing, b.Length(), w2);
  } else if (k == "Y") {
    SampleY(b, f, h);
  } else {
    HALLWAY_CHECK(k == "network") << "layout " << k << " not validated";
    SampleNetwork(b, f, h);
  }
  RelabelNodes(b.spec);
  return b.spec;
}

}  // namespace

void RelabelNodes(WorldSpec& spec) {
  for (std::size_t i = 0; i < spec.graph.nodes.size(); ++i) spec.graph.nodes[i].kind = InferNodeKind(spec.graph, i);
}

WorldSpec SampleLayout(const Family& family, std::uint64_t seed, const Rng& rng) {
  if (family.sampler == "default") return SampleSpec(family.layout, seed, kDefaultRanges);
  if (family.sampler == "rare") return SampleSpec(family.layout, seed, kRareRanges);
  std::string last;
  for (std::uint64_t attempt = 0; attempt < 100; ++attempt) {
    try {
      WorldSpec spec = SampleOnce(family, seed, rng.Fork(attempt));
      (void)ComputeLayoutGeometry(spec);
      return spec;
    } catch (const InputError& e) {
      last = e.what();
    }
  }
  ThrowInputError("family " + family.name, "no valid " + family.layout + " layout in 100 draws (last: " + last + ")");
}

}  // namespace hallway::sweep
