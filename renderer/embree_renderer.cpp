#include "renderer/embree_renderer.h"

#include <embree3/rtcore.h>
#include <emmintrin.h>

#include <algorithm>
#include <array>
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

constexpr int kBandRows = 4;
constexpr unsigned kNoHit = RTC_INVALID_GEOMETRY_ID;

// Embree's packet types by width.
template <int N> struct Packet;
template <> struct Packet<4> { using Type = RTCRayHit4; static void Intersect(const int* v, RTCScene s, RTCIntersectContext* c, Type* r) { rtcIntersect4(v, s, c, r); } };
template <> struct Packet<8> { using Type = RTCRayHit8; static void Intersect(const int* v, RTCScene s, RTCIntersectContext* c, Type* r) { rtcIntersect8(v, s, c, r); } };
template <> struct Packet<16> { using Type = RTCRayHit16; static void Intersect(const int* v, RTCScene s, RTCIntersectContext* c, Type* r) { rtcIntersect16(v, s, c, r); } };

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
};

// What shading needs of one triangle, gathered in one place.
struct TriangleShading {
  float n[3][3];
  float uv[3][2];
  std::uint16_t label;
  std::uint16_t material;
};

constexpr int kBatch = 16;

// A batch of up to 16 image points traced and shaded together, in
// structure-of-arrays form so the shading loops vectorise (SSE, 4 lanes;
// the same IEEE operations in the same order as scalar code, so the bytes
// do not depend on the vector width).
struct Batch {
  int n = 0;
  alignas(64) float u[kBatch];
  alignas(64) float v[kBatch];
  alignas(64) float dir[3][kBatch];  // world direction, camera z = 1: the hit distance is the z-depth
  alignas(64) float t[kBatch];       // hit distance (0 where nothing was hit)
  alignas(64) unsigned prim[kBatch]; // hit triangle or kNoHit
  alignas(64) float bu[kBatch];      // barycentrics of the hit
  alignas(64) float bv[kBatch];

  // World directions of the rays through (u, v).
  void Directions(const RayFrame& f) {
    for (int k = 0; k < kBatch; ++k) {
      const float x = (u[k] - f.cx) * f.inv_fx;
      const float y = (v[k] - f.cy) * f.inv_fy;
      for (int i = 0; i < 3; ++i) dir[i][k] = f.r[i][0] * x + f.r[i][1] * y + f.r[i][2];
    }
  }
  void SetHit(int k, bool hit, float tfar, unsigned primID, float hu, float hv) {
    t[k] = hit ? tfar : 0.0f;
    prim[k] = hit ? primID : kNoHit;
    bu[k] = hit ? hu : 0.0f;
    bv[k] = hit ? hv : 0.0f;
  }
};

// floor(x) as render_detail::FloorExact, written without branches so the
// loop around it vectorises.
inline float FloorSelect(float x) {
  const bool small = std::abs(x) < 8388608.0f;
  const float xs = small ? x : 0.0f;
  const float t = static_cast<float>(static_cast<int>(xs));
  const float r = t > xs ? t - 1.0f : t;
  return small ? r : x;
}

}  // namespace

struct EmbreeRenderer::Impl {
  RenderOptions options;
  EmbreeQuery query;
  World world;  // free space and spec, for the camera checks
  std::vector<TriangleShading> tri_shading;
  TextureAtlas atlas;
  SrgbTables srgb;
  std::array<float, 256> thresholds_inf;  // srgb.thresholds, then +inf
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  void Trace(const RayFrame& f, RTCIntersectContext* ctx, Batch& b) const {
    b.Directions(f);
    const int width = static_cast<int>(query);
    if (width == 1) {
      for (int k = 0; k < b.n; ++k) {
        RTCRayHit rh;
        rh.ray.org_x = f.org[0];
        rh.ray.org_y = f.org[1];
        rh.ray.org_z = f.org[2];
        rh.ray.dir_x = b.dir[0][k];
        rh.ray.dir_y = b.dir[1][k];
        rh.ray.dir_z = b.dir[2][k];
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.time = 0.0f;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = kNoHit;
        rh.hit.primID = kNoHit;
        rtcIntersect1(scene, ctx, &rh);
        b.SetHit(k, rh.hit.geomID != kNoHit, rh.ray.tfar, rh.hit.primID, rh.hit.u, rh.hit.v);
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
        rh.ray.org_x[k] = f.org[0];
        rh.ray.org_y[k] = f.org[1];
        rh.ray.org_z[k] = f.org[2];
        rh.ray.dir_x[k] = b.dir[0][i];  // i < kBatch; entries past n hold a valid copy
        rh.ray.dir_y[k] = b.dir[1][i];
        rh.ray.dir_z[k] = b.dir[2][i];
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
        b.SetHit(start + k, rh.hit.geomID[k] != kNoHit, rh.ray.tfar[k], rh.hit.primID[k], rh.hit.u[k], rh.hit.v[k]);
    }
  }

  // Linear radiance of every point of batch b (all kBatch entries; entries
  // that hit nothing get some value the caller ignores): barycentric
  // interpolation of the vertex normals and uvs, then renderer/shading.h's
  // SampleAlbedo and ShadeLinear, operation for operation (Eigen's Vector3f
  // dot product is n0^2 + (n1^2 + n2^2)), one stage at a time across the
  // batch so that the arithmetic vectorises.
  void ShadeBatch(const RayFrame& f, const Batch& b, float lin[3][kBatch]) const {
    alignas(64) float vn[3][3][kBatch];   // vertex i, component c
    alignas(64) float vuv[3][2][kBatch];
    alignas(64) float tpu[kBatch], tpv[kBatch];
    int mat[kBatch];
    for (int k = 0; k < kBatch; ++k) {
      const TriangleShading& s = tri_shading[b.prim[k] == kNoHit ? 0u : b.prim[k]];
      for (int i = 0; i < 3; ++i) {
        for (int c = 0; c < 3; ++c) vn[i][c][k] = s.n[i][c];
        for (int c = 0; c < 2; ++c) vuv[i][c][k] = s.uv[i][c];
      }
      mat[k] = s.material;
      tpu[k] = atlas.entries[s.material].texels_per_u;
      tpv[k] = atlas.entries[s.material].texels_per_v;
    }
    // Geometry and lighting (everything but the albedo), four lanes at a
    // time in SSE2: the scalar code's IEEE operations in its order (sqrt and
    // division are correctly rounded in both, max(0, x) is (0 < x) & x).
    alignas(64) float light[kBatch], fs[kBatch], ft[kBatch], s0[kBatch], t0[kBatch];
    const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps(), half = _mm_set1_ps(0.5f);
    const __m128 inv_range2 = _mm_set1_ps(1.0f / (render_detail::kLampRange * render_detail::kLampRange));
    const __m128 lamp_gain = _mm_set1_ps(render_detail::kLampGain), overhead_gain = _mm_set1_ps(render_detail::kOverheadGain);
    const __m128 ambient = _mm_set1_ps(render_detail::kAmbient);
    const __m128 org[3] = {_mm_set1_ps(f.org[0]), _mm_set1_ps(f.org[1]), _mm_set1_ps(f.org[2])};
    const auto floor4 = [&](__m128 x) {  // FloorExact
      const __m128 small = _mm_cmplt_ps(_mm_andnot_ps(_mm_set1_ps(-0.0f), x), _mm_set1_ps(8388608.0f));
      const __m128 xs = _mm_and_ps(small, x);
      const __m128 t = _mm_cvtepi32_ps(_mm_cvttps_epi32(xs));
      const __m128 r = _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, xs), one));
      return _mm_or_ps(_mm_and_ps(small, r), _mm_andnot_ps(small, x));
    };
    const auto interp = [](__m128 w0, __m128 hu, __m128 hv, const float* a0, const float* a1, const float* a2) {
      return _mm_add_ps(_mm_add_ps(_mm_mul_ps(w0, _mm_load_ps(a0)), _mm_mul_ps(hu, _mm_load_ps(a1))), _mm_mul_ps(hv, _mm_load_ps(a2)));
    };
    for (int k = 0; k < kBatch; k += 4) {
      const __m128 hu = _mm_load_ps(b.bu + k), hv = _mm_load_ps(b.bv + k);
      const __m128 w0 = _mm_sub_ps(_mm_sub_ps(one, hu), hv);
      __m128 n[3];
      for (int c = 0; c < 3; ++c) n[c] = interp(w0, hu, hv, vn[0][c] + k, vn[1][c] + k, vn[2][c] + k);
      const __m128 inv_n = _mm_div_ps(one, _mm_sqrt_ps(_mm_add_ps(_mm_mul_ps(n[0], n[0]), _mm_add_ps(_mm_mul_ps(n[1], n[1]), _mm_mul_ps(n[2], n[2])))));
      for (int c = 0; c < 3; ++c) n[c] = _mm_mul_ps(n[c], inv_n);
      const __m128 u = interp(w0, hu, hv, vuv[0][0] + k, vuv[1][0] + k, vuv[2][0] + k);
      const __m128 v = interp(w0, hu, hv, vuv[0][1] + k, vuv[1][1] + k, vuv[2][1] + k);
      // ShadeLinear: l = c_world - p_world, p_world = org + t dir.
      const __m128 t = _mm_load_ps(b.t + k);
      __m128 l[3];
      for (int c = 0; c < 3; ++c) l[c] = _mm_sub_ps(org[c], _mm_add_ps(org[c], _mm_mul_ps(t, _mm_load_ps(b.dir[c] + k))));
      const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(l[0], l[0]), _mm_mul_ps(l[1], l[1])), _mm_mul_ps(l[2], l[2]));
      const __m128 inv_d = _mm_div_ps(one, _mm_sqrt_ps(d2));
      const __m128 dot_l = _mm_mul_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(n[0], l[0]), _mm_mul_ps(n[1], l[1])), _mm_mul_ps(n[2], l[2])), inv_d);
      const __m128 cos_l = _mm_and_ps(_mm_cmplt_ps(zero, dot_l), dot_l);
      const __m128 lamp = _mm_div_ps(_mm_mul_ps(lamp_gain, cos_l), _mm_add_ps(one, _mm_mul_ps(d2, inv_range2)));
      const __m128 overhead = _mm_mul_ps(overhead_gain, _mm_and_ps(_mm_cmplt_ps(zero, n[2]), n[2]));
      _mm_store_ps(light + k, _mm_add_ps(_mm_add_ps(ambient, lamp), overhead));
      // SampleAlbedo, the float part.
      const __m128 s = _mm_sub_ps(_mm_mul_ps(u, _mm_load_ps(tpu + k)), half);
      const __m128 tt = _mm_sub_ps(_mm_mul_ps(v, _mm_load_ps(tpv + k)), half);
      const __m128 fs0 = floor4(s), ft0 = floor4(tt);
      _mm_store_ps(s0 + k, fs0);
      _mm_store_ps(t0 + k, ft0);
      _mm_store_ps(fs + k, _mm_sub_ps(s, fs0));
      _mm_store_ps(ft + k, _mm_sub_ps(tt, ft0));
    }
    // Texel fetches (scalar gathers) and sRGB decode.
    alignas(64) float a[3][kBatch], bb[3][kBatch], cc[3][kBatch], dd[3][kBatch];
    const float* decode = srgb.decode.data();
    for (int k = 0; k < kBatch; ++k) {
      const TextureAtlas::Entry& e = atlas.entries[mat[k]];
      const auto [c00, c10, c01, c11] = FetchBilinearTexels(atlas, e, s0[k], t0[k]);
      for (int c = 0; c < 3; ++c) {
        a[c][k] = decode[c00[c]];
        bb[c][k] = decode[c10[c]];
        cc[c][k] = decode[c01[c]];
        dd[c][k] = decode[c11[c]];
      }
    }
    // Bilinear blend and light.
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < kBatch; ++k) {
        const float top = a[c][k] + (bb[c][k] - a[c][k]) * fs[k];
        const float bottom = cc[c][k] + (dd[c][k] - cc[c][k]) * fs[k];
        lin[c][k] = (top + (bottom - top) * ft[k]) * light[k];
      }
    }
  }

  // SrgbTables::Encode without branches, split in two: the bucket of every
  // value in SSE2 (bucket 0 for x <= 0 and NaN, the last bucket, code 255,
  // for x >= 1), then one table lookup and one threshold comparison, with
  // thresholds[255] = +inf. Equal to Encode for every float: for 0 < x < 1
  // it is Encode; x <= 0 or NaN gives 0 + (thresholds[0] < x) = 0; x >= 1
  // gives 255 + 0.
  void EncodeBuckets(const float lin[3][kBatch], std::int32_t bucket[3][kBatch]) const {
    const __m128i last = _mm_set1_epi32(static_cast<std::int32_t>(srgb.bucket_code.size() - 1));
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < kBatch; k += 4) {
        const __m128 x = _mm_load_ps(lin[c] + k);
        const __m128i bits = _mm_and_si128(_mm_castps_si128(_mm_cmpgt_ps(x, _mm_setzero_ps())), _mm_castps_si128(x));
        const __m128i idx = _mm_srli_epi32(bits, render_detail::SrgbTables::kBucketShift);
        const __m128i over = _mm_cmpgt_epi32(idx, last);
        _mm_store_si128(reinterpret_cast<__m128i*>(bucket[c] + k), _mm_or_si128(_mm_and_si128(over, last), _mm_andnot_si128(over, idx)));
      }
    }
  }
  std::uint8_t EncodeFromBucket(float x, std::int32_t bucket) const {
    const std::uint8_t lo = srgb.bucket_code[static_cast<std::size_t>(bucket)];
    return static_cast<std::uint8_t>(lo + (thresholds_inf[lo] < x ? 1 : 0));
  }

  // One tile of the full render (bare = depth only, no shading).
  void RenderTile(const RayFrame& f, int x0, int y0, int x1, int y1, bool bare, RenderedImage& out) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    const int ss = options.supersampling;
    Batch b;
    alignas(64) float lin[3][kBatch];
    for (int row = y0; row < y1; ++row) {
      float* depth = out.depth.ptr<float>(row);
      std::uint16_t* labels = bare ? nullptr : out.labels.ptr<std::uint16_t>(row);
      std::uint8_t* bgr = bare ? nullptr : out.rgb.ptr<std::uint8_t>(row);
      for (int col = x0; col < x1; col += kBatch) {
        b.n = std::min(kBatch, x1 - col);
        for (int k = 0; k < kBatch; ++k) {
          b.u[k] = static_cast<float>(col + (k < b.n ? k : 0)) + 0.5f;
          b.v[k] = static_cast<float>(row) + 0.5f;
        }
        Trace(f, &ctx, b);
        for (int k = 0; k < b.n; ++k) depth[col + k] = b.prim[k] == kNoHit ? kNoDepth : b.t[k];
        if (bare) continue;
        for (int k = 0; k < b.n; ++k) labels[col + k] = b.prim[k] == kNoHit ? kLabelNothing : tri_shading[b.prim[k]].label;
        if (ss != 1) continue;
        for (int k = b.n; k < kBatch; ++k) b.prim[k] = kNoHit;
        ShadeBatch(f, b, lin);
        alignas(64) std::int32_t bucket[3][kBatch];
        EncodeBuckets(lin, bucket);
        std::uint8_t* px = bgr + 3 * col;
        for (int k = 0; k < b.n; ++k, px += 3) {
          if (b.prim[k] == kNoHit) {
            px[0] = px[1] = px[2] = 0;
          } else {
            px[0] = EncodeFromBucket(lin[2][k], bucket[2][k]);
            px[1] = EncodeFromBucket(lin[1][k], bucket[1][k]);
            px[2] = EncodeFromBucket(lin[0][k], bucket[0][k]);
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
        float sum[3] = {0.0f, 0.0f, 0.0f};
        for (int a = 0; a < ss; ++a) {
          b.n = ss;
          for (int k = 0; k < kBatch; ++k) {
            const int kk = k < ss ? k : 0;
            b.u[k] = static_cast<float>(col) + (static_cast<float>(kk) + 0.5f) / static_cast<float>(ss);
            b.v[k] = static_cast<float>(row) + (static_cast<float>(a) + 0.5f) / static_cast<float>(ss);
          }
          Trace(f, &ctx, b);
          for (int k = b.n; k < kBatch; ++k) b.prim[k] = kNoHit;
          ShadeBatch(f, b, lin);
          for (int k = 0; k < ss; ++k)
            if (b.prim[k] != kNoHit)
              for (int c = 0; c < 3; ++c) sum[c] += lin[c][k];
        }
        std::uint8_t* px = bgr + 3 * col;
        px[0] = srgb.Encode(sum[2] * inv);
        px[1] = srgb.Encode(sum[1] * inv);
        px[2] = srgb.Encode(sum[0] * inv);
      }
    }
  }

  void RenderAll(const PinholeIntrinsics& K, const Isometry3& T_world_camera, bool bare, RenderedImage& out) const {
    const RayFrame f(K, T_world_camera);
    // Tiles are bands of whole rows, so two threads never write into the
    // same cache line except where one band's last row meets the next's.
    const int tiles = (K.height + kBandRows - 1) / kBandRows;
    std::atomic<int> next{0};  // hands out tiles; each pixel's value does not depend on who renders it
    auto work = [&] {
      for (int t = next.fetch_add(1); t < tiles; t = next.fetch_add(1))
        RenderTile(f, 0, t * kBandRows, K.width, std::min(K.height, (t + 1) * kBandRows), bare, out);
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
  std::copy(impl_->srgb.thresholds.begin(), impl_->srgb.thresholds.end(), impl_->thresholds_inf.begin());
  impl_->thresholds_inf[255] = std::numeric_limits<float>::infinity();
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
