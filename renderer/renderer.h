#pragma once
// One interface, two headless CPU backends: Embree ray casting (the
// reference) and OSMesa rasterization (llvmpipe). A renderer is built once
// per world; each Render call draws one camera view.
//
// Outputs, all width x height:
//   rgb    CV_8UC3, BGR order (OpenCV's), sRGB-encoded
//   depth  CV_32FC1, z-depth in metres along the optical axis; kNoDepth (0)
//          where no surface is hit
//   labels CV_16UC1, 0 nothing, 1 ground, 2 ceiling, 100 + i wall i
// Same inputs give the same bytes on every run and every thread count.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

#include "engine/geometry/camera.h"

namespace hallway {

struct World;
class ThreadPool;

inline constexpr float kNoDepth = 0.0f;

struct RenderedImage {
  cv::Mat rgb;
  cv::Mat depth;
  cv::Mat labels;
};

enum class Backend { kEmbree, kOsmesa };

struct RenderOptions {
  // Threads a Render call uses (the calling one included); 0 uses every
  // hardware thread (or every thread of the pool passed to MakeRenderer).
  int threads = 0;
  // Samples per pixel side for rgb only (1 = none, 2 = 4 samples, ...);
  // depth and labels always come from the pixel centre.
  int supersampling = 1;
  bool IsValid(std::string* why) const;
  bool operator==(const RenderOptions&) const = default;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Draws the view of a camera with intrinsics K at T_world_camera.
  // Throws InputError for a bad camera (zero size, NaN pose, ...).
  virtual RenderedImage Render(const PinholeIntrinsics& K, const Isometry3& T_world_camera) = 0;
  virtual std::string_view name() const = 0;
};

// Throws InputError for an empty world or invalid options. Embree renders
// on `pool`'s threads when one is given (renderer/thread_pool.h; it must
// outlive the renderer), else on a pool of its own made here; OSMesa's
// threads are llvmpipe's (options.threads) and it takes no pool.
std::unique_ptr<Renderer> MakeRenderer(Backend backend, const World& world, const RenderOptions& options = {}, ThreadPool* pool = nullptr);

const char* ToString(Backend backend);
std::optional<Backend> BackendFromString(std::string_view name);

}  // namespace hallway
