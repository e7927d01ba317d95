#pragma once
// The renderable mesh of a world: walls extruded from the truth Psm's
// segments up to the ceiling, the floor and ceiling covering the free space,
// wall decorations (baseboards, doors, posters) as their own quads, every
// triangle labelled with its surface and given a material.

#include "worlds/world.h"

namespace hallway {

// Builds world.mesh and world.materials from world.spec, world.free_space
// and world.truth (which must already be set).
void BuildMeshAndMaterials(World& world);

}  // namespace hallway
