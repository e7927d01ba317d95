#pragma once
// Export of a world's mesh with materials through assimp (glTF binary, OBJ,
// PLY), readable by other tools, and import of a user's mesh whose vertical
// faces become walls and whose floor becomes the free space.

#include <filesystem>
#include <optional>
#include <string_view>

#include "worlds/world.h"

namespace hallway {

enum class MeshFormat { kGlb, kObj, kPly };
std::optional<MeshFormat> MeshFormatFromString(std::string_view name);
const char* FileExtension(MeshFormat format);  // "glb", "obj", "ply"

// Writes the mesh (and textures where the format carries them) to `file`.
// Throws InputError when the file cannot be written.
void ExportWorldMesh(const World& world, const std::filesystem::path& file, MeshFormat format);

struct MeshImportOptions {
  // Faces whose normal is within this angle of horizontal are walls;
  // upward-facing faces within it of vertical are floor (radians).
  double vertical_tolerance = 0.05;
  bool IsValid(std::string* why) const;
};

// A world from a user's mesh file (z up): free space from the floor faces,
// truth from DerivePsm, mesh and materials rebuilt as for generated worlds.
// Throws InputError naming the file and the reason.
World ImportWorldMesh(const std::filesystem::path& file, const MeshImportOptions& options = {});

}  // namespace hallway
