#pragma once
// The OSMesa rasterization backend: Mesa's llvmpipe through a 3.3 core
// profile context with GLSL shaders that mirror renderer/shading.h. All GL
// work runs on one worker thread owned by the renderer (OSMesa contexts are
// per thread), so Render may be called from any thread.
//
// Each Render draws the world mesh once, nearest triangles first (so the
// depth test spares the shader most hidden fragments), into a framebuffer
// object with three
// colour attachments (RGBA8UI sRGB codes, R16UI labels, R32F z-depth written
// by the fragment shader from the interpolated camera-space z) and a 32-bit
// float depth buffer (reversed z with an infinite far plane when
// glClipControl is available), then reads them back with glReadPixels.
//
// Threads: RenderOptions::threads is passed to llvmpipe as LP_NUM_THREADS
// (1 -> 0, i.e. rasterize on the GL thread; N -> N workers; 0 leaves
// llvmpipe's default, one per core). Mesa reads it once, when the first
// OSMesa context of the process is created, so the first OSMesa renderer
// of a process fixes the count for all later ones.

#include <memory>

#include "renderer/renderer.h"

namespace hallway {

class OsmesaRenderer final : public Renderer {
 public:
  // Throws InputError for an empty or inconsistent world or bad options,
  // std::runtime_error when no 3.3 core context can be created.
  OsmesaRenderer(const World& world, const RenderOptions& options);
  ~OsmesaRenderer() override;
  OsmesaRenderer(const OsmesaRenderer&) = delete;
  OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

  RenderedImage Render(const PinholeIntrinsics& K, const Isometry3& T_world_camera) override;
  std::string_view name() const override { return "osmesa"; }

  // The GL_VERSION and GL_RENDERER strings of the context.
  std::string GlVersion() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hallway
