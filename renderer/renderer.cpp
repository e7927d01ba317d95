#include "renderer/renderer.h"

namespace hallway {

bool RenderOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (threads < 0) return fail("threads must be >= 0 (0 = all hardware threads)");
  if (supersampling < 1 || supersampling > 8) return fail("supersampling must be in [1, 8]");
  return true;
}

const char* ToString(Backend backend) { return backend == Backend::kEmbree ? "embree" : "osmesa"; }

std::optional<Backend> BackendFromString(std::string_view name) {
  if (name == "embree") return Backend::kEmbree;
  if (name == "osmesa") return Backend::kOsmesa;
  return std::nullopt;
}

}  // namespace hallway
