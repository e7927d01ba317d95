// The default worlds embedded in the binary: one of each layout kind, drawn
// by SampleSpec from fixed seeds chosen so that each shows its kind well
// (docs/worlds.md, "Default worlds"). Widths 1.8-3 m, arms 6-15 m, ceilings
// 2.4-3 m come from the sampled ranges.
#include "worlds/generate.h"

namespace hallway {

std::vector<WorldSpec> DefaultWorldSpecs() {
  struct Default {
    const char* layout;
    std::uint64_t seed;
  };
  static constexpr Default kDefaults[] = {
      {"corridor", 1}, {"L", 2}, {"T", 3}, {"plus", 4}, {"Y", 5}, {"deadend", 6}, {"network", 29},
  };
  std::vector<WorldSpec> specs;
  for (const Default& d : kDefaults) specs.push_back(SampleSpec(d.layout, d.seed));
  return specs;
}

}  // namespace hallway
