#pragma once
// Test helpers of the renderer (header-only, used by renderer/*_test.cpp and
// renderer_bench.cpp, never by the shipped binary): a straight box corridor
// World built by hand, without the
// worlds generator, and an independent ray caster over the truth Psm (plain
// geometry, no Embree, no GL) that says which surface each pixel should see.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "engine/core/random.h"
#include "engine/geometry/camera.h"
#include "engine/geometry/line2.h"
#include "engine/model/psm.h"
#include "renderer/camera_poses.h"  // SampleCameraPoses, used beside these helpers
#include "worlds/world.h"

namespace hallway::render_testing {

// A textured test pattern: smooth gradients plus a checker of `cell` texels,
// tinted by `tint` (R, G, B in [0, 1]).
inline Texture PatternTexture(int size, int cell, const std::array<double, 3>& tint) {
  Texture t;
  t.width = t.height = size;
  t.rgb.resize(static_cast<std::size_t>(size) * size * 3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool on = ((x / cell) + (y / cell)) % 2 == 0;
      for (int c = 0; c < 3; ++c) {
        const double base = (on ? 0.75 : 0.45) + 0.2 * std::sin(0.37 * x + 0.23 * y + c);
        t.rgb[(static_cast<std::size_t>(y) * size + x) * 3 + c] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(base * tint[c], 0.0, 1.0)));
      }
    }
  return t;
}

// A box corridor [0, length] x [-width / 2, width / 2] with walls 0 (left,
// y = +w/2), 1 (end, x = length), 2 (right, y = -w/2), 3 (start, x = 0).
inline World BoxCorridor(double length = 10.0, double width = 2.0, double height = 2.5) {
  World w;
  w.spec.layout = "corridor";
  w.spec.ceiling_height = height;
  const double h = 0.5 * width;
  w.free_space.regions.push_back(Polygon2{{Vec2(0, -h), Vec2(length, -h), Vec2(length, h), Vec2(0, h)}, {}});
  // Free space on the right of first -> second.
  const std::vector<std::pair<Vec2, Vec2>> segs = {
      {Vec2(0, h), Vec2(length, h)}, {Vec2(length, h), Vec2(length, -h)}, {Vec2(length, -h), Vec2(0, -h)}, {Vec2(0, -h), Vec2(0, h)}};
  for (int i = 0; i < 4; ++i)
    w.truth.walls.push_back(MakeWall(i, {WallSegment{{segs[i].first, EndpointType::kDihedral}, {segs[i].second, EndpointType::kDihedral}}}));

  w.materials.push_back({"floor", PatternTexture(64, 8, {0.8, 0.7, 0.6}), {1.0f, 1.0f}});
  w.materials.push_back({"ceiling", PatternTexture(32, 16, {0.9, 0.9, 0.9}), {2.0f, 2.0f}});
  w.materials.push_back({"wall", PatternTexture(64, 4, {0.6, 0.8, 0.9}), {0.5f, 0.5f}});
  Mesh& m = w.mesh;
  auto quad = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, const Eigen::Vector3f& d, const Eigen::Vector3f& n,
                  const std::array<Eigen::Vector2f, 4>& uv, std::uint16_t label, std::uint16_t material) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const auto& p : {a, b, c, d}) m.positions.push_back(p);
    for (int i = 0; i < 4; ++i) {
      m.normals.push_back(n);
      m.uvs.push_back(uv[i]);
    }
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
    for (int i = 0; i < 2; ++i) {
      m.labels.push_back(label);
      m.materials.push_back(material);
    }
  };
  const float L = static_cast<float>(length), H = static_cast<float>(h), Z = static_cast<float>(height);
  using V3 = Eigen::Vector3f;
  using V2 = Eigen::Vector2f;
  quad(V3(0, -H, 0), V3(L, -H, 0), V3(L, H, 0), V3(0, H, 0), V3(0, 0, 1), {V2(0, -H), V2(L, -H), V2(L, H), V2(0, H)}, kLabelGround, 0);
  quad(V3(0, -H, Z), V3(0, H, Z), V3(L, H, Z), V3(L, -H, Z), V3(0, 0, -1), {V2(0, -H), V2(0, H), V2(L, H), V2(L, -H)}, kLabelCeiling, 1);
  for (int i = 0; i < 4; ++i) {
    const Vec2 a = segs[i].first, b = segs[i].second;
    const Vec2 n2 = w.truth.walls[i].segments[0].free_normal();
    const float len = static_cast<float>((b - a).norm());
    const V3 a0(static_cast<float>(a.x()), static_cast<float>(a.y()), 0), b0(static_cast<float>(b.x()), static_cast<float>(b.y()), 0);
    quad(a0, b0, b0 + V3(0, 0, Z), a0 + V3(0, 0, Z), V3(static_cast<float>(n2.x()), static_cast<float>(n2.y()), 0),
         {V2(0, 0), V2(len, 0), V2(len, Z), V2(0, Z)}, WallLabel(i), 2);
  }
  return w;
}

// The surface the ray through pixel (col, row) meets first, found from the
// truth Psm (walls as vertical rectangles from the ground to the ceiling)
// and the ground and ceiling planes. `ambiguous` is set when surfaces
// grown by `slack` metres would also be met within a relative 1e-4 of the
// nearest hit (a corner or an edge, where rounding may pick either).
struct TruthHit {
  std::uint16_t label = kLabelNothing;
  double depth = 0.0;
  bool ambiguous = false;
};

inline TruthHit TraceTruth(const Psm& psm, double ceiling, const PinholeIntrinsics& K, const Isometry3& T_world_camera, int col, int row,
                           double slack = 1e-3) {
  const Vec3 d = T_world_camera.linear() * K.Ray(col + 0.5, row + 0.5);  // camera z = 1: t is z-depth
  const Vec3 c = T_world_camera.translation();
  struct Cand {
    double t;
    std::uint16_t label;
    bool exact;
  };
  std::vector<Cand> cands;
  // Walls enclose the free space, so a ground or ceiling hit outside it is
  // always behind a wall hit: the planes need no bounds.
  auto plane = [&](double z, std::uint16_t label) {
    if (std::abs(d.z()) < 1e-15) return;
    const double t = (z - c.z()) / d.z();
    if (t > 0) cands.push_back({t, label, true});
  };
  plane(0.0, kLabelGround);
  plane(ceiling, kLabelCeiling);
  const Vec2 c2(c.x(), c.y()), d2(d.x(), d.y());
  for (const Wall& w : psm.walls) {
    for (const WallSegment& s : w.segments) {
      const Vec2 dir = s.direction();
      for (int grown = 0; grown < 2; ++grown) {
        const double g = grown ? slack : 0.0;
        const Segment2 seg{s.first.p - g * dir, s.second.p + g * dir};
        const auto t = RaySegmentHit(c2, d2, seg);
        if (!t || *t <= 0) continue;
        const double z = c.z() + *t * d.z();
        if (z < -g || z > ceiling + g) continue;
        cands.push_back({*t, WallLabel(w.id), grown == 0 && z >= 0 && z <= ceiling});
      }
    }
  }
  TruthHit best;
  double best_t = std::numeric_limits<double>::infinity();
  for (const Cand& k : cands)
    if (k.exact && k.t < best_t) {
      best_t = k.t;
      best.label = k.label;
    }
  if (!std::isfinite(best_t)) return best;
  best.depth = best_t;
  for (const Cand& k : cands)
    if (k.label != best.label && k.t <= best_t * (1.0 + 1e-4)) best.ambiguous = true;
  // The ground and ceiling meet every wall at its foot and top: a hit within
  // slack of z = 0 or z = ceiling on a wall is an edge.
  const double z = c.z() + best_t * d.z();
  if (IsWallLabel(best.label) && (z < slack || z > ceiling - slack)) best.ambiguous = true;
  return best;
}

}  // namespace hallway::render_testing
