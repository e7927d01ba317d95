#pragma once
// The renderable form of a world: triangles tagged with the surface they
// belong to (ground, ceiling, or wall i of the truth Psm) and a material.
// Both renderer backends draw exactly this mesh with these materials.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hallway {

// Per-pixel and per-triangle surface labels (16-bit): 0 nothing, 1 ground,
// 2 ceiling, 100 + i wall with id i.
inline constexpr std::uint16_t kLabelNothing = 0;
inline constexpr std::uint16_t kLabelGround = 1;
inline constexpr std::uint16_t kLabelCeiling = 2;
inline constexpr std::uint16_t kLabelWallBase = 100;
inline std::uint16_t WallLabel(int wall_id) { return static_cast<std::uint16_t>(kLabelWallBase + wall_id); }
inline bool IsWallLabel(std::uint16_t label) { return label >= kLabelWallBase; }
inline int WallIdOfLabel(std::uint16_t label) { return static_cast<int>(label) - kLabelWallBase; }

// An 8-bit RGB texture (sRGB-encoded), row-major, tightly packed. Width and
// height are powers of two. Row 0 is texture coordinate t = 0 (the bottom
// of a wall, z = 0), column 0 is s = 0.
struct Texture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
};

// A material: an albedo texture tiled over the surface. Texture coordinates
// are in metres on the surface; the texture covers `tile_size_m` metres
// (u, v) before it repeats: (s, t) = (u / tile_size_m[0], v / tile_size_m[1])
// wrapped to [0, 1) (repeat), and texel (column, row) = (floor(s * width),
// floor(t * height)) for nearest sampling (TexelAt below), so both backends
// read the same texels.
struct Material {
  std::string name;
  Texture albedo;
  std::array<float, 2> tile_size_m{1.0f, 1.0f};
  // Fingerprint of the recipe the texture was baked from (0: unknown), so a
  // rebuilt world can keep textures it already has (worlds/mesh_builder.h).
  std::uint64_t bake_key = 0;
};

// The texel of `material` nearest-sampled at surface coordinates `uv_m`
// (metres), repeat-wrapped: a pointer to its three bytes (R, G, B).
inline const std::uint8_t* TexelAt(const Material& material, const Eigen::Vector2f& uv_m) {
  const Texture& t = material.albedo;
  const float s = uv_m.x() / material.tile_size_m[0];
  const float r = uv_m.y() / material.tile_size_m[1];
  const float fs = s - std::floor(s), fr = r - std::floor(r);
  int col = static_cast<int>(fs * static_cast<float>(t.width));
  int row = static_cast<int>(fr * static_cast<float>(t.height));
  col = col < 0 ? 0 : (col >= t.width ? t.width - 1 : col);
  row = row < 0 ? 0 : (row >= t.height ? t.height - 1 : row);
  return &t.rgb[(static_cast<std::size_t>(row) * t.width + col) * 3];
}

struct Mesh {
  std::vector<Eigen::Vector3f> positions;  // world frame, metres
  std::vector<Eigen::Vector3f> normals;    // per vertex, unit, facing free space
  std::vector<Eigen::Vector2f> uvs;        // metres on the surface
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from free space
  std::vector<std::uint16_t> labels;       // per triangle
  std::vector<std::uint16_t> materials;    // per triangle: index into World::materials

  std::size_t TriangleCount() const { return triangles.size(); }
};

}  // namespace hallway
