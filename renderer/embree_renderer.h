#pragma once
// The Embree 3 ray-casting backend (the reference). The scene (one triangle
// geometry holding the whole world mesh) is built once in the constructor;
// Render casts one primary ray per pixel centre (plus supersampling rays for
// rgb) in packets along image rows, bands of 4 whole rows handed to the
// threads of a pool (passed in, or the renderer's own made once in the
// constructor), and shades each packet's hits together in SSE2
// (renderer/shading.h's model; see docs/renderer.md). Every pixel is a pure
// function of the inputs, so the bytes do not depend on the thread count.

#include <memory>

#include "renderer/renderer.h"

namespace hallway {

class ThreadPool;

// How primary rays are handed to Embree: one at a time (rtcIntersect1) or
// as packets of 4, 8 or 16 along an image row (rtcIntersect4/8/16). Packets
// of 16 are the fastest on this machine (AVX-512; `hallway bench render`).
enum class EmbreeQuery { kSingle = 1, kPacket4 = 4, kPacket8 = 8, kPacket16 = 16 };

class EmbreeRenderer final : public Renderer {
 public:
  // Throws InputError for an empty or inconsistent world or bad options.
  // With a `pool` (which must outlive the renderer), Render uses at most
  // options.threads of its threads (0: all); without one, the renderer
  // makes its own of options.threads threads.
  EmbreeRenderer(const World& world, const RenderOptions& options, EmbreeQuery query = EmbreeQuery::kPacket16, ThreadPool* pool = nullptr);
  ~EmbreeRenderer() override;
  EmbreeRenderer(const EmbreeRenderer&) = delete;
  EmbreeRenderer& operator=(const EmbreeRenderer&) = delete;

  RenderedImage Render(const PinholeIntrinsics& K, const Isometry3& T_world_camera) override;
  std::string_view name() const override { return "embree"; }

  // The bare primary-ray loop with no shading and no outputs but the hit
  // distance (CV_32FC1, z-depth): the ceiling the renderer is measured
  // against in `hallway bench render`. Same tiling and threads as Render.
  cv::Mat CastPrimaryRays(const PinholeIntrinsics& K, const Isometry3& T_world_camera);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hallway
