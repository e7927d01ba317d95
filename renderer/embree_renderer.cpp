#include "renderer/embree_renderer.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/error.h"
#include "renderer/render_checks.h"
#include "renderer/shading.h"
#include "worlds/world.h"

namespace hallway {

using render_detail::SrgbTables;
using render_detail::TextureAtlas;

namespace {

constexpr int kTile = 16;
constexpr unsigned kNoHit = RTC_INVALID_GEOMETRY_ID;

// Embree's packet types by width.
template <int N> struct Packet;
template <> struct Packet<4> { using Type = RTCRayHit4; static void Intersect(const int* v, RTCScene s, RTCIntersectContext* c, Type* r) { rtcIntersect4(v, s, c, r); } };
template <> struct Packet<8> { using Type = RTCRayHit8; static void Intersect(const int* v, RTCScene s, RTCIntersectContext* c, Type* r) { rtcIntersect8(v, s, c, r); } };
template <> struct Packet<16> { using Type = RTCRayHit16; static void Intersect(const int* v, RTCScene s, RTCIntersectContext* c, Type* r) { rtcIntersect16(v, s, c, r); } };

struct Hit {
  float t = 0.0f;
  unsigned prim = kNoHit;
  float u = 0.0f;
  float v = 0.0f;
};

// Camera data in float, shared by every ray of one Render call.
struct RayFrame {
  float org[3];
  float r[3][3];  // R_world_camera, r[i][j] row i column j
  float cx, cy, inv_fx, inv_fy;

  RayFrame(const PinholeIntrinsics& K, const Isometry3& T_world_camera) {
    const Vec3 c = T_world_camera.translation();
    for (int i = 0; i < 3; ++i) {
      org[i] = static_cast<float>(c[i]);
      for (int j = 0; j < 3; ++j) r[i][j] = static_cast<float>(T_world_camera.linear()(i, j));
    }
    cx = static_cast<float>(K.cx);
    cy = static_cast<float>(K.cy);
    inv_fx = static_cast<float>(1.0 / K.fx);
    inv_fy = static_cast<float>(1.0 / K.fy);
  }
  // World direction of the ray through image point (u, v), camera z = 1,
  // so the hit distance is the z-depth.
  void Direction(float u, float v, float d[3]) const {
    const float x = (u - cx) * inv_fx;
    const float y = (v - cy) * inv_fy;
    for (int i = 0; i < 3; ++i) d[i] = r[i][0] * x + r[i][1] * y + r[i][2];
  }
};

// What shading needs of one triangle, gathered in one place.
struct TriangleShading {
  float n[3][3];
  float uv[3][2];
  std::uint16_t label;
  std::uint16_t material;
};

// A batch of up to 16 image points to trace together.
struct Batch {
  int n = 0;
  float u[16];
  float v[16];
  Hit hit[16];
  float dir[16][3];
};

}  // namespace

struct EmbreeRenderer::Impl {
  RenderOptions options;
  EmbreeQuery query;
  World world;  // free space and spec, for the camera checks
  std::vector<TriangleShading> tri_shading;
  TextureAtlas atlas;
  SrgbTables srgb;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  void Trace(const RayFrame& f, RTCIntersectContext* ctx, Batch& b) const {
    for (int k = 0; k < b.n; ++k) f.Direction(b.u[k], b.v[k], b.dir[k]);
    const int width = static_cast<int>(query);
    if (width == 1) {
      for (int k = 0; k < b.n; ++k) {
        RTCRayHit rh;
        rh.ray.org_x = f.org[0];
        rh.ray.org_y = f.org[1];
        rh.ray.org_z = f.org[2];
        rh.ray.dir_x = b.dir[k][0];
        rh.ray.dir_y = b.dir[k][1];
        rh.ray.dir_z = b.dir[k][2];
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.time = 0.0f;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = kNoHit;
        rh.hit.primID = kNoHit;
        rtcIntersect1(scene, ctx, &rh);
        b.hit[k] = rh.hit.geomID == kNoHit ? Hit{} : Hit{rh.ray.tfar, rh.hit.primID, rh.hit.u, rh.hit.v};
      }
      return;
    }
    if (width == 4) return TraceN<4>(f, ctx, b);
    if (width == 8) return TraceN<8>(f, ctx, b);
    return TraceN<16>(f, ctx, b);
  }

  template <int N>
  void TraceN(const RayFrame& f, RTCIntersectContext* ctx, Batch& b) const {
    for (int start = 0; start < b.n; start += N) {
      alignas(64) typename Packet<N>::Type rh;
      alignas(64) int valid[N];
      for (int k = 0; k < N; ++k) {
        const int i = start + k;
        valid[k] = i < b.n ? -1 : 0;
        const int s = i < b.n ? i : start;
        rh.ray.org_x[k] = f.org[0];
        rh.ray.org_y[k] = f.org[1];
        rh.ray.org_z[k] = f.org[2];
        rh.ray.dir_x[k] = b.dir[s][0];
        rh.ray.dir_y[k] = b.dir[s][1];
        rh.ray.dir_z[k] = b.dir[s][2];
        rh.ray.tnear[k] = 0.0f;
        rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
        rh.ray.time[k] = 0.0f;
        rh.ray.mask[k] = 0xFFFFFFFFu;
        rh.ray.id[k] = 0;
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = kNoHit;
        rh.hit.primID[k] = kNoHit;
      }
      Packet<N>::Intersect(valid, scene, ctx, &rh);
      for (int k = 0; k < N && start + k < b.n; ++k)
        b.hit[start + k] = rh.hit.geomID[k] == kNoHit ? Hit{} : Hit{rh.ray.tfar[k], rh.hit.primID[k], rh.hit.u[k], rh.hit.v[k]};
    }
  }

  // Linear radiance of hit k of batch b (barycentric interpolation of the
  // vertex normals and uvs, then renderer/shading.h).
  Eigen::Vector3f Shade(const RayFrame& f, const Batch& b, int k) const {
    const Hit& h = b.hit[k];
    const TriangleShading& s = tri_shading[h.prim];
    const float w0 = 1.0f - h.u - h.v;
    Eigen::Vector3f n;
    for (int c = 0; c < 3; ++c) n[c] = w0 * s.n[0][c] + h.u * s.n[1][c] + h.v * s.n[2][c];
    n *= 1.0f / std::sqrt(n.dot(n));
    const float u = w0 * s.uv[0][0] + h.u * s.uv[1][0] + h.v * s.uv[2][0];
    const float v = w0 * s.uv[0][1] + h.u * s.uv[1][1] + h.v * s.uv[2][1];
    const Eigen::Vector3f c_world(f.org[0], f.org[1], f.org[2]);
    const Eigen::Vector3f p_world(f.org[0] + h.t * b.dir[k][0], f.org[1] + h.t * b.dir[k][1], f.org[2] + h.t * b.dir[k][2]);
    const Eigen::Vector3f albedo = render_detail::SampleAlbedo(atlas, srgb, s.material, u, v);
    return render_detail::ShadeLinear(albedo, p_world, n, c_world);
  }

  // One tile of the full render (bare = depth only, no shading).
  void RenderTile(const RayFrame& f, int x0, int y0, int x1, int y1, bool bare, RenderedImage& out) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    const int ss = options.supersampling;
    const int width = std::max(1, static_cast<int>(query));
    Batch b;
    for (int row = y0; row < y1; ++row) {
      float* depth = out.depth.ptr<float>(row);
      std::uint16_t* labels = bare ? nullptr : out.labels.ptr<std::uint16_t>(row);
      std::uint8_t* bgr = bare ? nullptr : out.rgb.ptr<std::uint8_t>(row);
      for (int col = x0; col < x1; col += std::min(width, 16)) {
        b.n = std::min(std::min(width, 16), x1 - col);
        for (int k = 0; k < b.n; ++k) {
          b.u[k] = static_cast<float>(col + k) + 0.5f;
          b.v[k] = static_cast<float>(row) + 0.5f;
        }
        Trace(f, &ctx, b);
        for (int k = 0; k < b.n; ++k) {
          const Hit& h = b.hit[k];
          depth[col + k] = h.prim == kNoHit ? kNoDepth : h.t;
          if (bare) continue;
          labels[col + k] = h.prim == kNoHit ? kLabelNothing : tri_shading[h.prim].label;
          if (ss == 1) {
            std::uint8_t* px = bgr + 3 * (col + k);
            if (h.prim == kNoHit) {
              px[0] = px[1] = px[2] = 0;
            } else {
              const Eigen::Vector3f lin = Shade(f, b, k);
              px[0] = srgb.Encode(lin.z());
              px[1] = srgb.Encode(lin.y());
              px[2] = srgb.Encode(lin.x());
            }
          }
        }
      }
    }
    if (bare || ss == 1) return;
    // Supersampled rgb: ss x ss rays per pixel on a regular grid, summed in
    // a fixed order in linear space, then encoded.
    const float inv = 1.0f / static_cast<float>(ss * ss);
    for (int row = y0; row < y1; ++row) {
      std::uint8_t* bgr = out.rgb.ptr<std::uint8_t>(row);
      for (int col = x0; col < x1; ++col) {
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        for (int a = 0; a < ss; ++a) {
          b.n = ss;
          for (int k = 0; k < ss; ++k) {
            b.u[k] = static_cast<float>(col) + (static_cast<float>(k) + 0.5f) / static_cast<float>(ss);
            b.v[k] = static_cast<float>(row) + (static_cast<float>(a) + 0.5f) / static_cast<float>(ss);
          }
          Trace(f, &ctx, b);
          for (int k = 0; k < ss; ++k)
            if (b.hit[k].prim != kNoHit) sum += Shade(f, b, k);
        }
        const Eigen::Vector3f lin = sum * inv;
        std::uint8_t* px = bgr + 3 * col;
        px[0] = srgb.Encode(lin.z());
        px[1] = srgb.Encode(lin.y());
        px[2] = srgb.Encode(lin.x());
      }
    }
  }

  void RenderAll(const PinholeIntrinsics& K, const Isometry3& T_world_camera, bool bare, RenderedImage& out) const {
    const RayFrame f(K, T_world_camera);
    const int tiles_x = (K.width + kTile - 1) / kTile;
    const int tiles_y = (K.height + kTile - 1) / kTile;
    const int tiles = tiles_x * tiles_y;
    std::atomic<int> next{0};  // hands out tiles; each pixel's value does not depend on who renders it
    auto work = [&] {
      for (int t = next.fetch_add(1); t < tiles; t = next.fetch_add(1)) {
        const int tx = t % tiles_x, ty = t / tiles_x;
        RenderTile(f, tx * kTile, ty * kTile, std::min(K.width, (tx + 1) * kTile), std::min(K.height, (ty + 1) * kTile), bare, out);
      }
    };
    int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, tiles);
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
  }
};

EmbreeRenderer::EmbreeRenderer(const World& world, const RenderOptions& options, EmbreeQuery query) : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("render options", why);
  render_detail::CheckWorldForRendering(world);
  impl_->options = options;
  impl_->query = query;
  impl_->world.spec = world.spec;
  impl_->world.free_space = world.free_space;
  impl_->atlas = TextureAtlas::Build(world.materials);
  for (std::size_t t = 0; t < world.mesh.triangles.size(); ++t) {
    TriangleShading s;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t v = world.mesh.triangles[t][i];
      for (int c = 0; c < 3; ++c) s.n[i][c] = world.mesh.normals[v][c];
      for (int c = 0; c < 2; ++c) s.uv[i][c] = world.mesh.uvs[v][c];
    }
    s.label = world.mesh.labels[t];
    s.material = world.mesh.materials[t];
    impl_->tri_shading.push_back(s);
  }

  // One build thread: the BVH, and so the hit reported on a shared edge, is
  // the same whatever the machine's core count.
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw std::runtime_error("embree: rtcNewDevice failed (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  const Mesh& m = world.mesh;
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.positions.size()));
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    for (int c = 0; c < 3; ++c) v[3 * i + c] = m.positions[i][c];
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangles.size()));
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) idx[3 * t + c] = m.triangles[t][c];
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
  const RTCError err = rtcGetDeviceError(impl_->device);
  if (err != RTC_ERROR_NONE) throw std::runtime_error("embree: scene build failed (error " + std::to_string(err) + ")");
}

EmbreeRenderer::~EmbreeRenderer() = default;

RenderedImage EmbreeRenderer::Render(const PinholeIntrinsics& K, const Isometry3& T_world_camera) {
  render_detail::CheckCamera(impl_->world, K, T_world_camera);
  RenderedImage out;
  out.rgb = cv::Mat(K.height, K.width, CV_8UC3);
  out.depth = cv::Mat(K.height, K.width, CV_32FC1);
  out.labels = cv::Mat(K.height, K.width, CV_16UC1);
  impl_->RenderAll(K, T_world_camera, false, out);
  return out;
}

cv::Mat EmbreeRenderer::CastPrimaryRays(const PinholeIntrinsics& K, const Isometry3& T_world_camera) {
  render_detail::CheckCamera(impl_->world, K, T_world_camera);
  RenderedImage out;
  out.depth = cv::Mat(K.height, K.width, CV_32FC1);
  impl_->RenderAll(K, T_world_camera, true, out);
  return out.depth;
}

}  // namespace hallway
