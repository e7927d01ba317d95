// GenerateWorld (worlds/generate.h): the layout with its truth, then the
// mesh and the baked materials.
#include "worlds/generate.h"
#include "worlds/mesh_builder.h"

namespace hallway {

World GenerateWorld(const WorldSpec& spec) {
  World world = GenerateLayout(spec);
  BuildMeshAndMaterials(world);
  return world;
}

}  // namespace hallway
