#pragma once
// The renderable mesh of a world: walls extruded from the truth Psm's
// segments up to the ceiling, the floor and ceiling covering the free space,
// wall decorations (baseboards, doors, posters) as their own quads, every
// triangle labelled with its surface and given a material.
//
// Decorations split the wall quad (a grid of cells in the wall's plane, no
// T-junctions) rather than floating in front of it, so every wall triangle
// lies exactly on its wall's plane and depth is exact. See docs/meshes.md.

#include "worlds/materials.h"
#include "worlds/world.h"

namespace hallway {

// Builds world.mesh and world.materials from world.spec, world.free_space
// and world.truth (which must already be set). Textures are baked once per
// material (BakeMaterials); when world.materials already holds the
// materials baked for the same (seed, richness) they are kept, not re-baked.
void BuildMeshAndMaterials(World& world);

// The mesh alone, for a material plan (no texels baked): floor and ceiling
// triangulated exactly from `free_space`, walls from `truth` up to
// spec.ceiling_height, decorations placed per wall segment.
Mesh BuildMesh(const WorldSpec& spec, const FloorPlan& free_space, const Psm& truth, const MaterialPlan& plan);

}  // namespace hallway
