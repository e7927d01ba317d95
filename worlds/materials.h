#pragma once
// Procedural, seeded materials of a world and the decorations placed on its
// walls. Everything is a pure function of (seed, MaterialSpec): draws come
// from Rng(seed, Stream::kMaterials), forked per material and per wall
// segment, so the same spec gives the same texels and the same decorations.
//
// Richness r in [0, 1] (MaterialSpec::richness) scales the wall features:
// paint noise amplitude, baseboards (r > 0 only), door and poster density.
// At r = 0 every wall texture is one uniform colour (no texel differs) and
// walls carry no decorations; floor tiles and ceiling keep their grid so the
// ground stays textured. See docs/meshes.md.
//
// Planning (cheap) is apart from baking (texels, the costly part), so the
// mesh can be built and benchmarked without baking.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/random.h"
#include "worlds/mesh.h"
#include "worlds/world.h"

namespace hallway {

enum class MaterialKind { kFloorTiles, kCeiling, kPaint, kBaseboard, kDoor, kPoster };

// How to bake one material: kind, size, colours and pattern parameters.
struct MaterialRecipe {
  MaterialKind kind = MaterialKind::kPaint;
  std::string name;
  std::uint64_t seed = 0;      // world seed
  std::uint64_t sub_stream = 0;  // fork of Stream::kMaterials for this material
  double richness = 1.0;
  int width = 256;   // texels, power of two
  int height = 256;  // texels, power of two
  std::array<float, 2> tile_size_m{1.0f, 1.0f};
  std::array<float, 3> base_rgb{0.8f, 0.8f, 0.8f};  // [0, 1], sRGB-encoded
};

// A rectangle on a wall segment, in metres: u along the segment from its
// first endpoint, v up from the ground. The material's texture covers it
// once (its tile size is the rectangle's size).
struct WallDecoration {
  int material = 0;  // index into MaterialPlan::recipes
  double u0 = 0.0, u1 = 0.0;
  double v0 = 0.0, v1 = 0.0;
};

// A fixed-size decoration kind (a door or a poster design).
struct DecorationKind {
  int material = 0;
  double width = 1.0;
  double height = 1.0;
  double bottom = 0.0;  // height of its lower edge above the ground
};

// The materials of a world (not yet baked) and what walls may carry.
struct MaterialPlan {
  double richness = 1.0;
  std::vector<MaterialRecipe> recipes;  // index = material index in the mesh
  int floor = 0;
  int ceiling = 0;
  std::vector<int> paints;  // wall paint variants
  int baseboard = -1;       // -1: no baseboards
  double baseboard_height = 0.1;
  std::vector<DecorationKind> doors;
  std::vector<DecorationKind> posters;
};

// The plan for a world seed and material spec (richness clamped to [0, 1]).
MaterialPlan PlanMaterials(std::uint64_t seed, const MaterialSpec& spec);

// The paint variant of wall `wall_id` (index into plan.recipes).
int PaintOfWall(const MaterialPlan& plan, std::uint64_t seed, int wall_id);

// Doors and posters along a wall segment of `length` metres under a ceiling
// at `height` metres: disjoint, sorted by u, at least 0.2 m from the
// segment's ends. Draws from Rng(seed, kMaterials) forked by (wall, segment).
std::vector<WallDecoration> PlaceDecorations(const MaterialPlan& plan, std::uint64_t seed, int wall_id,
                                             int segment_index, double length, double height);

// Fingerprint of everything a recipe's texels depend on (never 0).
std::uint64_t RecipeKey(const MaterialRecipe& recipe);

// Bakes one material's texture (RGB8, row 0 at v = 0); its bake_key is
// RecipeKey(recipe).
Material BakeMaterial(const MaterialRecipe& recipe);
// Bakes every material of the plan, in order.
std::vector<Material> BakeMaterials(const MaterialPlan& plan);

// The mean colour of a texture (RGB, 0..255), for formats without textures.
std::array<float, 3> MeanColour(const Texture& texture);

}  // namespace hallway
