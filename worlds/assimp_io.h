#pragma once
// Export of a world's mesh with materials through assimp (glTF binary, OBJ,
// PLY), readable by other tools, and import of a user's mesh whose vertical
// faces become walls and whose floor becomes the free space.
//
// Exports: one assimp mesh per (surface label, material), named
// "ground/<material>", "ceiling/<material>" or "wall_<id>/<material>".
//   glb  textures embedded as PNG; the root node turns hallway's z-up world
//        into glTF's y-up (viewers show it upright).
//   obj  z-up as stored; FILE.mtl and FILE_<material>.png written beside it.
//   ply  z-up; no textures: each vertex carries its material's mean colour.
// Texture coordinates are normalised by each material's tile size and use
// repeat wrapping, so the exported textures tile exactly as the renderers'.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "worlds/world.h"

namespace hallway {

enum class MeshFormat { kGlb, kObj, kPly };
std::optional<MeshFormat> MeshFormatFromString(std::string_view name);
const char* FileExtension(MeshFormat format);  // "glb", "obj", "ply"

// Writes the mesh (and textures where the format carries them) to `file`.
// Throws InputError when the file cannot be written.
void ExportWorldMesh(const World& world, const std::filesystem::path& file, MeshFormat format);

// Which axis of the file points up.
enum class UpAxis {
  kAuto,  // y for .gltf / .glb (the glTF convention), z for every other format
  kZ,
  kY,
};

struct MeshImportOptions {
  // Faces whose normal is within this angle of horizontal are walls;
  // upward-facing faces within it of vertical are floor (radians).
  double vertical_tolerance = 0.05;
  // The file's up axis.
  UpAxis up_axis = UpAxis::kAuto;
  // Floor faces are the upward faces within this height (metres) of the
  // lowest one; the world is shifted so that level is z = 0.
  double floor_tolerance = 0.02;
  // Vertices closer than this are one; boundary vertices this close to the
  // line through their neighbours are dropped, and boundary edges whose
  // lines differ by less than this (metres, radians) are one wall. Covers
  // the float rounding of mesh files.
  double weld_tolerance = 1e-4;
  // Seed and texture richness of the materials of the rebuilt mesh.
  std::uint64_t seed = 0;
  double richness = 1.0;
  bool IsValid(std::string* why) const;
};

// A world from a user's mesh file: free space from the union of the floor
// faces (Boost.Polygon, exact on a 10 um grid, vertices mapped back to the
// file's), truth from DerivePsm, mesh and materials rebuilt as for
// generated worlds; ceiling height from the top of the vertical faces. The
// spec has layout "mesh" and an empty graph. Throws InputError naming the
// file and the reason (unreadable, no floor, no walls, invalid options).
World ImportWorldMesh(const std::filesystem::path& file, const MeshImportOptions& options = {});

}  // namespace hallway
