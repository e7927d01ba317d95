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

// A region's vertices and floor triangles (computed before any output so the
// mesh arrays can be reserved once).
struct RegionTriangles {
  std::vector<Vec2> vertices;
  std::vector<std::array<int, 3>> triangles;
};

void AddFloorAndCeiling(const std::vector<RegionTriangles>& regions, double height, const MaterialPlan& plan,
                        MeshWriter& out) {
  const Eigen::Vector3f up(0, 0, 1), down(0, 0, -1);
  for (const RegionTriangles& region : regions) {
    if (region.triangles.empty()) continue;
    const std::vector<Vec2>& vertices = region.vertices;
    std::vector<std::uint32_t> floor_index(vertices.size()), ceiling_index(vertices.size());
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const Vec2& p = vertices[k];
      floor_index[k] = out.Vertex({p.x(), p.y(), 0.0}, up, p);
      ceiling_index[k] = out.Vertex({p.x(), p.y(), height}, down, p);
    }
    for (const auto& t : region.triangles) {  // counter-clockwise from above
      out.Triangle(floor_index[t[0]], floor_index[t[1]], floor_index[t[2]], kLabelGround, plan.floor);
    }
    for (const auto& t : region.triangles) {  // counter-clockwise from below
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

// One wall segment as a grid of cells split at every decoration edge (u
// along the segment from its first endpoint, v up).
struct SegmentGrid {
  const Wall* wall = nullptr;
  const WallSegment* segment = nullptr;
  int paint = 0;
  bool baseboard = false;
  std::vector<WallDecoration> decorations;
  std::vector<double> us, vs;
  std::size_t cells() const { return (us.size() - 1) * (vs.size() - 1); }
};

SegmentGrid PlanSegment(const Wall& wall, int segment_index, const WorldSpec& spec, const MaterialPlan& plan,
                        int paint) {
  SegmentGrid grid;
  grid.wall = &wall;
  grid.segment = &wall.segments[segment_index];
  grid.paint = paint;
  const double length = grid.segment->length(), height = spec.ceiling_height;
  grid.decorations = PlaceDecorations(plan, spec.seed, wall.id, segment_index, length, height);
  std::vector<double> us{0.0, length}, vs{0.0, height};
  grid.baseboard = plan.baseboard >= 0 && plan.baseboard_height < height;
  if (grid.baseboard) vs.push_back(plan.baseboard_height);
  for (const WallDecoration& d : grid.decorations) {
    us.insert(us.end(), {d.u0, d.u1});
    vs.insert(vs.end(), {d.v0, d.v1});
  }
  grid.us = SortedBreaks(std::move(us), length);
  grid.vs = SortedBreaks(std::move(vs), height);
  return grid;
}

// The cells of a segment as triangles; positions along the segment are
// interpolated from its endpoints (exact at both ends).
void AddWallSegment(const SegmentGrid& grid, const MaterialPlan& plan, MeshWriter& out) {
  const WallSegment& seg = *grid.segment;
  const double length = seg.length();
  const Vec2 a = seg.first.p, b = seg.second.p;
  const Vec2 n2 = seg.free_normal();
  const Eigen::Vector3f normal(static_cast<float>(n2.x()), static_cast<float>(n2.y()), 0.0f);
  const std::uint16_t label = WallLabel(grid.wall->id);
  // Paint and baseboard run continuously along the wall's line.
  const double s0 = seg.direction().dot(a);
  const std::vector<double>& us = grid.us;
  const std::vector<double>& vs = grid.vs;

  auto at = [&](double u) -> Vec2 { return u >= length ? b : (u <= 0.0 ? a : Vec2(a + (b - a) * (u / length))); };
  std::vector<Vec2> ps(us.size());
  for (std::size_t i = 0; i < us.size(); ++i) ps[i] = at(us[i]);
  // Paint and baseboard cells share the grid's vertices (their uv is the
  // wall's own); decoration cells get their own four.
  constexpr std::uint32_t kNone = ~std::uint32_t{0};
  std::vector<std::uint32_t> shared(us.size() * vs.size(), kNone);
  auto wall_vertex = [&](std::size_t i, std::size_t j) {
    std::uint32_t& index = shared[i * vs.size() + j];
    if (index == kNone) index = out.Vertex({ps[i].x(), ps[i].y(), vs[j]}, normal, Vec2(us[i] + s0, vs[j]));
    return index;
  };
  // Decorations are sorted along u and disjoint, so at most one covers a
  // column: walk them alongside the columns.
  std::size_t next_decoration = 0;
  for (std::size_t i = 0; i + 1 < us.size(); ++i) {
    const double uc = 0.5 * (us[i] + us[i + 1]);
    while (next_decoration < grid.decorations.size() && grid.decorations[next_decoration].u1 <= uc) ++next_decoration;
    const WallDecoration* column = nullptr;
    if (next_decoration < grid.decorations.size() && grid.decorations[next_decoration].u0 < uc) {
      column = &grid.decorations[next_decoration];
    }
    for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
      const double vc = 0.5 * (vs[j] + vs[j + 1]);
      const WallDecoration* decoration = column != nullptr && vc > column->v0 && vc < column->v1 ? column : nullptr;
      std::array<std::uint32_t, 4> q;  // (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)
      int material = grid.paint;
      if (decoration == nullptr) {
        if (grid.baseboard && vc < plan.baseboard_height) material = plan.baseboard;
        q = {wall_vertex(i, j), wall_vertex(i + 1, j), wall_vertex(i + 1, j + 1), wall_vertex(i, j + 1)};
      } else {
        material = decoration->material;
        const Vec2 origin(decoration->u0, decoration->v0);
        auto own = [&](std::size_t ci, std::size_t cj) {
          return out.Vertex({ps[ci].x(), ps[ci].y(), vs[cj]}, normal, Vec2(us[ci], vs[cj]) - origin);
        };
        q = {own(i, j), own(i + 1, j), own(i + 1, j + 1), own(i, j + 1)};
      }
      // Counter-clockwise seen from free space: first -> second runs to the
      // viewer's right, up is up.
      out.Triangle(q[0], q[1], q[2], label, material);
      out.Triangle(q[0], q[2], q[3], label, material);
    }
  }
}

}  // namespace

Mesh BuildMesh(const WorldSpec& spec, const FloorPlan& free_space, const Psm& truth, const MaterialPlan& plan) {
  HALLWAY_CHECK(std::isfinite(spec.ceiling_height) && spec.ceiling_height > 0) << spec.ceiling_height;
  std::vector<RegionTriangles> regions;
  std::size_t vertices = 0, triangles = 0;
  for (const Polygon2& region : free_space.regions) {
    regions.push_back({PolygonVertices(region), TriangulatePolygon(region)});
    vertices += 2 * regions.back().vertices.size();
    triangles += 2 * regions.back().triangles.size();
  }
  std::vector<SegmentGrid> grids;
  for (const Wall& wall : truth.walls) {
    const int paint = PaintOfWall(plan, spec.seed, wall.id);
    for (int k = 0; k < static_cast<int>(wall.segments.size()); ++k) {
      if (wall.segments[k].length() <= kMinCell) continue;
      grids.push_back(PlanSegment(wall, k, spec, plan, paint));
      vertices += 4 * grids.back().cells();  // at most
      triangles += 2 * grids.back().cells();
    }
  }
  Mesh mesh;
  mesh.positions.reserve(vertices);
  mesh.normals.reserve(vertices);
  mesh.uvs.reserve(vertices);
  mesh.triangles.reserve(triangles);
  mesh.labels.reserve(triangles);
  mesh.materials.reserve(triangles);
  MeshWriter out(&mesh);
  AddFloorAndCeiling(regions, spec.ceiling_height, plan, out);
  for (const SegmentGrid& grid : grids) AddWallSegment(grid, plan, out);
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
