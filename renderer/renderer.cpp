#include "renderer/renderer.h"

#include "engine/core/error.h"
#include "renderer/embree_renderer.h"
#include "renderer/osmesa_renderer.h"

namespace hallway {

bool RenderOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (threads < 0) return fail("threads must be >= 0 (0 = all hardware threads)");
  if (threads > 256) return fail("threads must be at most 256");
  if (supersampling < 1 || supersampling > 8) return fail("supersampling must be in [1, 8]");
  return true;
}

std::unique_ptr<Renderer> MakeRenderer(Backend backend, const World& world, const RenderOptions& options, ThreadPool* pool) {
  if (backend == Backend::kEmbree) return std::make_unique<EmbreeRenderer>(world, options, EmbreeQuery::kPacket16, pool);
  return std::make_unique<OsmesaRenderer>(world, options);
}

const char* ToString(Backend backend) { return backend == Backend::kEmbree ? "embree" : "osmesa"; }

std::optional<Backend> BackendFromString(std::string_view name) {
  if (name == "embree") return Backend::kEmbree;
  if (name == "osmesa") return Backend::kOsmesa;
  return std::nullopt;
}

}  // namespace hallway
