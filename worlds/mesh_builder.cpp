#include "worlds/mesh_builder.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "worlds/triangulate.h"

namespace hallway {
namespace {

// Breaks closer than this (metres) are merged, so no sliver cells appear.
constexpr double kMinCell = 1e-6;

class MeshWriter {
 public:
  explicit MeshWriter(Mesh* mesh) : mesh_(mesh) {}

  std::uint32_t Vertex(const Vec3& p, const Eigen::Vector3f& n, const Vec2& uv) {
    mesh_->positions.push_back(p.cast<float>());
    mesh_->normals.push_back(n);
    mesh_->uvs.push_back(uv.cast<float>());
    return static_cast<std::uint32_t>(mesh_->positions.size() - 1);
  }
  void Triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint16_t label, int material) {
    mesh_->triangles.push_back({a, b, c});
    mesh_->labels.push_back(label);
    mesh_->materials.push_back(static_cast<std::uint16_t>(material));
  }

 private:
  Mesh* mesh_;
};

void AddFloorAndCeiling(const FloorPlan& free_space, double height, const MaterialPlan& plan, MeshWriter& out) {
  const Eigen::Vector3f up(0, 0, 1), down(0, 0, -1);
  for (const Polygon2& region : free_space.regions) {
    const std::vector<Vec2> vertices = PolygonVertices(region);
    const std::vector<std::array<int, 3>> triangles = TriangulatePolygon(region);
    if (triangles.empty()) continue;
    std::vector<std::uint32_t> floor_index(vertices.size()), ceiling_index(vertices.size());
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const Vec2& p = vertices[k];
      floor_index[k] = out.Vertex({p.x(), p.y(), 0.0}, up, p);
      ceiling_index[k] = out.Vertex({p.x(), p.y(), height}, down, p);
    }
    for (const auto& t : triangles) {  // counter-clockwise from above
      out.Triangle(floor_index[t[0]], floor_index[t[1]], floor_index[t[2]], kLabelGround, plan.floor);
    }
    for (const auto& t : triangles) {  // counter-clockwise from below
      out.Triangle(ceiling_index[t[0]], ceiling_index[t[2]], ceiling_index[t[1]], kLabelCeiling, plan.ceiling);
    }
  }
}

std::vector<double> SortedBreaks(std::vector<double> breaks, double hi) {
  for (double& b : breaks) b = std::clamp(b, 0.0, hi);
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> out;
  for (double b : breaks) {
    if (out.empty() || b - out.back() > kMinCell) out.push_back(b);
  }
  if (hi - out.back() <= kMinCell) out.back() = hi;
  return out;
}

// One wall segment as a grid of cells split at every decoration edge; each
// cell has its own four vertices so decorations get their own uv origin.
void AddWallSegment(const Wall& wall, int segment_index, const WorldSpec& spec, const MaterialPlan& plan,
                    int paint, MeshWriter& out) {
  const WallSegment& seg = wall.segments[segment_index];
  const double length = seg.length();
  if (length <= kMinCell) return;
  const double height = spec.ceiling_height;
  const Vec2 a = seg.first.p, b = seg.second.p;
  const Vec2 dir = seg.direction();
  const Vec2 n2 = seg.free_normal();
  const Eigen::Vector3f normal(static_cast<float>(n2.x()), static_cast<float>(n2.y()), 0.0f);
  const std::uint16_t label = WallLabel(wall.id);
  // Paint and baseboard run continuously along the wall's line.
  const double s0 = dir.dot(a);

  const std::vector<WallDecoration> decorations =
      PlaceDecorations(plan, spec.seed, wall.id, segment_index, length, height);
  std::vector<double> us{0.0, length}, vs{0.0, height};
  const bool baseboard = plan.baseboard >= 0 && plan.baseboard_height < height;
  if (baseboard) vs.push_back(plan.baseboard_height);
  for (const WallDecoration& d : decorations) {
    us.insert(us.end(), {d.u0, d.u1});
    vs.insert(vs.end(), {d.v0, d.v1});
  }
  us = SortedBreaks(std::move(us), length);
  vs = SortedBreaks(std::move(vs), height);

  auto at = [&](double u) -> Vec2 { return u >= length ? b : (u <= 0.0 ? a : Vec2(a + (b - a) * (u / length))); };
  for (std::size_t i = 0; i + 1 < us.size(); ++i) {
    const double u0 = us[i], u1 = us[i + 1];
    const Vec2 p0 = at(u0), p1 = at(u1);
    for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
      const double v0 = vs[j], v1 = vs[j + 1];
      const double uc = 0.5 * (u0 + u1), vc = 0.5 * (v0 + v1);
      int material = paint;
      Vec2 origin(-s0, 0.0);  // uv = (u, v) - origin: paint runs on along the wall
      bool decorated = false;
      for (const WallDecoration& d : decorations) {
        if (uc > d.u0 && uc < d.u1 && vc > d.v0 && vc < d.v1) {
          material = d.material;
          origin = Vec2(d.u0, d.v0);
          decorated = true;
          break;
        }
      }
      if (!decorated && baseboard && vc < plan.baseboard_height) material = plan.baseboard;
      auto uv = [&](double u, double v) { return Vec2(u - origin.x(), v - origin.y()); };
      const std::uint32_t q0 = out.Vertex({p0.x(), p0.y(), v0}, normal, uv(u0, v0));
      const std::uint32_t q1 = out.Vertex({p1.x(), p1.y(), v0}, normal, uv(u1, v0));
      const std::uint32_t q2 = out.Vertex({p1.x(), p1.y(), v1}, normal, uv(u1, v1));
      const std::uint32_t q3 = out.Vertex({p0.x(), p0.y(), v1}, normal, uv(u0, v1));
      // Counter-clockwise seen from free space: first -> second runs to the
      // viewer's right, up is up.
      out.Triangle(q0, q1, q2, label, material);
      out.Triangle(q0, q2, q3, label, material);
    }
  }
}

}  // namespace

Mesh BuildMesh(const WorldSpec& spec, const FloorPlan& free_space, const Psm& truth, const MaterialPlan& plan) {
  HALLWAY_CHECK(std::isfinite(spec.ceiling_height) && spec.ceiling_height > 0) << spec.ceiling_height;
  Mesh mesh;
  MeshWriter out(&mesh);
  AddFloorAndCeiling(free_space, spec.ceiling_height, plan, out);
  for (const Wall& wall : truth.walls) {
    const int paint = PaintOfWall(plan, spec.seed, wall.id);
    for (int k = 0; k < static_cast<int>(wall.segments.size()); ++k) {
      AddWallSegment(wall, k, spec, plan, paint, out);
    }
  }
  return mesh;
}

void BuildMeshAndMaterials(World& world) {
  const MaterialPlan plan = PlanMaterials(world.spec.seed, world.spec.materials);
  world.mesh = BuildMesh(world.spec, world.free_space, world.truth, plan);
  bool cached = world.materials.size() == plan.recipes.size();
  for (std::size_t k = 0; cached && k < plan.recipes.size(); ++k) {
    cached = world.materials[k].bake_key == RecipeKey(plan.recipes[k]);
  }
  if (!cached) world.materials = BakeMaterials(plan);
}

}  // namespace hallway
