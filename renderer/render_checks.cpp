#include "renderer/render_checks.h"

#include <cmath>
#include <limits>
#include <string>

#include "engine/core/error.h"

namespace hallway::render_detail {

void CheckWorldForRendering(const World& world) {
  const Mesh& m = world.mesh;
  if (m.triangles.empty()) ThrowInputError("world", "the mesh has no triangles (an empty world cannot be rendered)");
  if (world.materials.empty()) ThrowInputError("world", "the world has no materials");
  if (m.normals.size() != m.positions.size() || m.uvs.size() != m.positions.size())
    ThrowInputError("world.mesh", "positions, normals and uvs must have one entry per vertex (got " + std::to_string(m.positions.size()) + ", " +
                                      std::to_string(m.normals.size()) + ", " + std::to_string(m.uvs.size()) + ")");
  if (m.labels.size() != m.triangles.size() || m.materials.size() != m.triangles.size())
    ThrowInputError("world.mesh", "labels and materials must have one entry per triangle");
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    if (!m.positions[i].allFinite() || !m.normals[i].allFinite() || !m.uvs[i].allFinite())
      ThrowInputError("world.mesh.vertex[" + std::to_string(i) + "]", "position, normal or uv is not finite");
  }
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (std::uint32_t v : m.triangles[t])
      if (v >= m.positions.size()) ThrowInputError("world.mesh.triangles[" + std::to_string(t) + "]", "vertex index " + std::to_string(v) + " out of range");
    if (m.materials[t] >= world.materials.size())
      ThrowInputError("world.mesh.materials[" + std::to_string(t) + "]", "material " + std::to_string(m.materials[t]) + " does not exist");
  }
}

void CheckCamera(const CameraSpace& space, const PinholeIntrinsics& K, const Isometry3& T_world_camera) {
  std::string why;
  if (!K.IsValid(&why)) ThrowInputError("camera intrinsics", why);
  const Eigen::Matrix4d& T = T_world_camera.matrix();
  if (!T.allFinite()) ThrowInputError("camera pose", "T_world_camera has a NaN or infinite entry");
  const Eigen::Matrix3d R = T_world_camera.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0)
    ThrowInputError("camera pose", "the rotation of T_world_camera is not a proper rotation");
  const Vec3 c = T_world_camera.translation();
  const Vec2 p(c.x(), c.y());
  const bool inside = space.free_space.Contains(p);
  const double clearance = space.free_space.DistanceToBoundary(p);
  const std::string at = "camera at (" + FormatNumber(c.x()) + ", " + FormatNumber(c.y()) + ", " + FormatNumber(c.z()) + ")";
  if (space.free_space.regions.empty()) ThrowInputError("world", "the world has no free space");
  if (!inside) ThrowInputError(at, "is outside the world's free space (inside or behind a wall)");
  if (clearance < kMinWallClearance) ThrowInputError(at, "is within " + FormatNumber(kMinWallClearance) + " m of a wall (" + FormatNumber(clearance) + " m)");
  if (c.z() < kMinWallClearance || c.z() > space.ceiling_height - kMinWallClearance)
    ThrowInputError(at, "height must be between the ground and the ceiling (" + FormatNumber(space.ceiling_height) + " m)");
}

}  // namespace hallway::render_detail
