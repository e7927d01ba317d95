#pragma once
// The renderable form of a world: triangles tagged with the surface they
// belong to (ground, ceiling, or wall i of the truth Psm) and a material.
// Both renderer backends draw exactly this mesh with these materials.

#include <array>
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

// An 8-bit RGB texture, row-major, tightly packed.
struct Texture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
};

// A material: an albedo texture tiled over the surface. Texture coordinates
// are in metres on the surface; the texture covers `tile_size_m` metres
// (u, v) before it repeats.
struct Material {
  std::string name;
  Texture albedo;
  std::array<float, 2> tile_size_m{1.0f, 1.0f};
};

struct Mesh {
  std::vector<Eigen::Vector3f> positions;  // world frame, metres
  std::vector<Eigen::Vector3f> normals;    // per vertex, unit, facing free space
  std::vector<Eigen::Vector2f> uvs;        // metres on the surface
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from free space
  std::vector<std::uint16_t> labels;       // per triangle
  std::vector<std::uint16_t> materials;    // per triangle: index into World::materials
};

}  // namespace hallway
