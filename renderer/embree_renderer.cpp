#include "renderer/embree_renderer.h"

#include <embree3/rtcore.h>
#include <emmintrin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "renderer/render_checks.h"
#include "renderer/shading.h"
#include "renderer/thread_pool.h"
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

// What shading needs of one triangle, in one cache line. The values sit in
// three 4-lane rows so that four triangles' rows load as four SSE vectors
// and one 4 x 4 transpose turns them into per-lane vectors (structure of
// arrays) without scalar gathers. Row q2 holds integers as float bits.
struct alignas(64) TriangleShading {
  float q0[4];  // normal x, y, z; texel coordinate s at corner 0
  float q1[4];  // s at corners 1, 2; texel coordinate t at corners 0, 1
  float q2[4];  // t at corner 2; the material's atlas offset, stride, and masks (width - 1) | (height - 1) << 16
  std::uint16_t label;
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

}  // namespace

struct EmbreeRenderer::Impl {
  RenderOptions options;
  EmbreeQuery query;
  std::unique_ptr<ThreadPool> own_pool;  // when none is passed in
  ThreadPool* pool = nullptr;
  render_detail::CameraSpace camera_space;  // for the per-view camera checks
  // Triangle t at t + 1; entry 0 stands for "nothing hit" (label 0, valid
  // texel data), so kNoHit + 1, which wraps to 0, needs no branch.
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

  // Per-pixel geometry and lighting of batch b, four lanes at a time in
  // SSE2: the texel coordinates interpolated from the triangle corners
  // (barycentric), floored, and the light factor of ShadeLinear. The same
  // IEEE operations in the same order as the scalar formulas of
  // renderer/shading.h from the lamp vector L = -t dir on (sqrt and
  // division are correctly rounded in both, max(0, x) is (0 < x) & x), so
  // the bytes equal those of scalar code fed that L.
  struct Lit {
    alignas(64) float light[kBatch];
    // Byte offsets (unsigned, so they widen to pointers for free): the
    // footprint's first texel (FootprintIndex) in TextureAtlas::linear, and
    // its second row from its first (the material's stride).
    alignas(64) std::uint32_t footprint[kBatch];
    alignas(64) std::uint32_t row[kBatch];
    alignas(64) float fs[kBatch];  // s - floor(s), t - floor(t)
    alignas(64) float ft[kBatch];
  };
  void LightBatch(const Batch& b, Lit& lit) const {
    const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps();
    const __m128 inv_range2 = _mm_set1_ps(1.0f / (render_detail::kLampRange * render_detail::kLampRange));
    const __m128 lamp_gain = _mm_set1_ps(render_detail::kLampGain), overhead_gain = _mm_set1_ps(render_detail::kOverheadGain);
    const __m128 ambient = _mm_set1_ps(render_detail::kAmbient);
    const __m128 sign = _mm_set1_ps(-0.0f);
    for (int k = 0; k < kBatch; k += 4) {
      // The triangles' rows as per-lane vectors: where the four points hit
      // one triangle (most groups: walls and floor are large), its three
      // rows broadcast lane by lane; else four triangles' rows transposed.
      __m128 nx, ny, nz, sc0, sc1, sc2, tc0, tc1, tc2, offset, stride, masks;
      const unsigned* prim = b.prim + k;
      if (prim[0] == prim[1] && prim[0] == prim[2] && prim[0] == prim[3]) {
        const TriangleShading& tri = tri_shading[prim[0] + 1u];
        const __m128 q0 = _mm_load_ps(tri.q0), q1 = _mm_load_ps(tri.q1), q2 = _mm_load_ps(tri.q2);
        nx = _mm_shuffle_ps(q0, q0, 0x00), ny = _mm_shuffle_ps(q0, q0, 0x55), nz = _mm_shuffle_ps(q0, q0, 0xAA), sc0 = _mm_shuffle_ps(q0, q0, 0xFF);
        sc1 = _mm_shuffle_ps(q1, q1, 0x00), sc2 = _mm_shuffle_ps(q1, q1, 0x55), tc0 = _mm_shuffle_ps(q1, q1, 0xAA), tc1 = _mm_shuffle_ps(q1, q1, 0xFF);
        tc2 = _mm_shuffle_ps(q2, q2, 0x00), offset = _mm_shuffle_ps(q2, q2, 0x55), stride = _mm_shuffle_ps(q2, q2, 0xAA), masks = _mm_shuffle_ps(q2, q2, 0xFF);
      } else {
        const TriangleShading* tri[4];
        for (int i = 0; i < 4; ++i) tri[i] = &tri_shading[prim[i] + 1u];
        nx = _mm_load_ps(tri[0]->q0), ny = _mm_load_ps(tri[1]->q0), nz = _mm_load_ps(tri[2]->q0), sc0 = _mm_load_ps(tri[3]->q0);
        _MM_TRANSPOSE4_PS(nx, ny, nz, sc0);
        sc1 = _mm_load_ps(tri[0]->q1), sc2 = _mm_load_ps(tri[1]->q1), tc0 = _mm_load_ps(tri[2]->q1), tc1 = _mm_load_ps(tri[3]->q1);
        _MM_TRANSPOSE4_PS(sc1, sc2, tc0, tc1);
        tc2 = _mm_load_ps(tri[0]->q2), offset = _mm_load_ps(tri[1]->q2), stride = _mm_load_ps(tri[2]->q2), masks = _mm_load_ps(tri[3]->q2);
        _MM_TRANSPOSE4_PS(tc2, offset, stride, masks);
      }
      // Barycentric interpolation, (w0 a0 + u a1) + v a2.
      const __m128 hu = _mm_load_ps(b.bu + k), hv = _mm_load_ps(b.bv + k);
      const __m128 w0 = _mm_sub_ps(_mm_sub_ps(one, hu), hv);
      const __m128 s = _mm_add_ps(_mm_add_ps(_mm_mul_ps(w0, sc0), _mm_mul_ps(hu, sc1)), _mm_mul_ps(hv, sc2));
      const __m128 t = _mm_add_ps(_mm_add_ps(_mm_mul_ps(w0, tc0), _mm_mul_ps(hu, tc1)), _mm_mul_ps(hv, tc2));
      // ShadeLinear's L = c_world - p_world with p_world = org + t dir is
      // -t dir: computed as that, without the round trip through p_world.
      const __m128 dist = _mm_load_ps(b.t + k);
      __m128 l[3];
      for (int c = 0; c < 3; ++c) l[c] = _mm_xor_ps(sign, _mm_mul_ps(dist, _mm_load_ps(b.dir[c] + k)));
      const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(l[0], l[0]), _mm_mul_ps(l[1], l[1])), _mm_mul_ps(l[2], l[2]));
      const __m128 n_dot_l = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, l[0]), _mm_mul_ps(ny, l[1])), _mm_mul_ps(nz, l[2]));
      const __m128 cos_part = _mm_and_ps(_mm_cmplt_ps(zero, n_dot_l), n_dot_l);
      const __m128 lamp = _mm_div_ps(_mm_mul_ps(lamp_gain, cos_part), _mm_mul_ps(_mm_sqrt_ps(d2), _mm_add_ps(one, _mm_mul_ps(d2, inv_range2))));
      const __m128 overhead = _mm_mul_ps(overhead_gain, _mm_and_ps(_mm_cmplt_ps(zero, nz), nz));
      _mm_store_ps(lit.light + k, _mm_add_ps(_mm_add_ps(ambient, lamp), overhead));
      // SampleAlbedo's float part and FootprintIndex.
      // s, t > 0 (TriangleTexelCoords) and below 2^23: the truncation is the floor.
      const __m128i si = _mm_cvttps_epi32(s), ti = _mm_cvttps_epi32(t);
      const __m128 s0 = _mm_cvtepi32_ps(si), t0 = _mm_cvtepi32_ps(ti);
      _mm_store_ps(lit.fs + k, _mm_sub_ps(s, s0));
      _mm_store_ps(lit.ft + k, _mm_sub_ps(t, t0));
      const __m128i m = _mm_castps_si128(masks);
      const __m128i x0 = _mm_and_si128(si, _mm_and_si128(m, _mm_set1_epi32(0xFFFF)));
      const __m128i y0 = _mm_and_si128(ti, _mm_srli_epi32(m, 16));
      // y0 * stride in one pmaddwd (SSE2 has no 32-bit multiply): y0 < 2^14
      // and stride <= 2^14 + 1 fill the low 16 bits of their lanes, so the
      // 16-bit products summed pairwise are the exact 32-bit products.
      const __m128i row = _mm_madd_epi16(y0, _mm_castps_si128(stride));
      const __m128i index = _mm_add_epi32(_mm_add_epi32(_mm_castps_si128(offset), row), x0);
      constexpr int kTexelShift = 4;  // 16 bytes a texel
      _mm_store_si128(reinterpret_cast<__m128i*>(lit.footprint + k), _mm_slli_epi32(index, kTexelShift));
      _mm_store_si128(reinterpret_cast<__m128i*>(lit.row + k), _mm_slli_epi32(_mm_castps_si128(stride), kTexelShift));
    }
  }

  // Linear radiance (r, g, b, 0) of every point of batch b, one pixel per
  // SSE vector: the four texels of the bilinear footprint are one load
  // each from the pre-decoded atlas, blended with the channels as lanes
  // (SampleAlbedo's operations, per channel), times the light. Points that
  // hit nothing get 0, which encodes to black.
  void ShadeBatch(const Batch& b, float lin[kBatch][4]) const {
    Lit lit;
    LightBatch(b, lit);
    const char* texels = reinterpret_cast<const char*>(atlas.linear.data());
    for (int k = 0; k < kBatch; ++k) {
      if (b.prim[k] == kNoHit) {
        _mm_store_ps(lin[k], _mm_setzero_ps());
        continue;
      }
      const float* c00 = reinterpret_cast<const float*>(texels + lit.footprint[k]);
      const float* c01 = reinterpret_cast<const float*>(texels + lit.footprint[k] + lit.row[k]);
      const __m128 a = _mm_loadu_ps(c00), bb = _mm_loadu_ps(c00 + 4), c = _mm_loadu_ps(c01), d = _mm_loadu_ps(c01 + 4);
      const __m128 fs = _mm_set1_ps(lit.fs[k]), ft = _mm_set1_ps(lit.ft[k]);
      const __m128 top = _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(bb, a), fs));
      const __m128 bottom = _mm_add_ps(c, _mm_mul_ps(_mm_sub_ps(d, c), fs));
      const __m128 albedo = _mm_add_ps(top, _mm_mul_ps(_mm_sub_ps(bottom, top), ft));
      _mm_store_ps(lin[k], _mm_mul_ps(albedo, _mm_set1_ps(lit.light[k])));
    }
  }

  // SrgbTables::Encode of the eight values of a and b without branches,
  // as 16-bit codes in that order: the bucket of each in SSE2 (bits 0, so
  // bucket 0, for x <= 0 and NaN), saturated to 16 signed bits (the table
  // has 2^15 buckets, code 255 from 1.0 on), then per value one 16-bit
  // extract and two 16-bit inserts straight from the table entry (its low
  // half, the in-bucket threshold, and its high half, the code), and the
  // in-bucket comparison in SSE2 (both sides < 2^15, so signed 16-bit
  // compares are exact). Equal to Encode for every float: for 0 < x < 1 it
  // is Encode; x <= 0 or NaN is bucket 0 (code 0, no threshold); x >= 1 is
  // a bucket of code 255 with no threshold.
  __m128i Encode8(__m128 a, __m128 b) const {
    const auto bits = [](__m128 x) { return _mm_and_si128(_mm_castps_si128(_mm_cmpgt_ps(x, _mm_setzero_ps())), _mm_castps_si128(x)); };
    const __m128i bits_a = bits(a), bits_b = bits(b);
    constexpr int kShift = render_detail::SrgbTables::kBucketShift;
    const __m128i bucket = _mm_packs_epi32(_mm_srli_epi32(bits_a, kShift), _mm_srli_epi32(bits_b, kShift));
    const __m128i mask = _mm_set1_epi32(static_cast<std::int32_t>(render_detail::SrgbTables::kLowMask));
    const __m128i low = _mm_packs_epi32(_mm_and_si128(bits_a, mask), _mm_and_si128(bits_b, mask));
    const std::uint32_t* table = srgb.buckets.data();
    __m128i split = _mm_setzero_si128(), code = _mm_setzero_si128();
    [&]<int... k>(std::integer_sequence<int, k...>) {
      // Little endian: an entry's low half is at its address, its high half 2 bytes on.
      // The lane is a template argument: _mm_extract_epi16 needs a constant (clang checks it).
      const auto entry = [&]<int lane>() { return reinterpret_cast<const std::uint16_t*>(table + static_cast<unsigned>(_mm_extract_epi16(bucket, lane))); };
      ((split = _mm_insert_epi16(split, entry.template operator()<k>()[0], k), code = _mm_insert_epi16(code, entry.template operator()<k>()[1], k)), ...);
    }(std::make_integer_sequence<int, 8>{});
    return _mm_sub_epi16(code, _mm_cmpgt_epi16(low, split));  // the comparison is -1 where the value is above the threshold
  }

  // Pixels' radiances (r, g, b, unused) in BGR channel order, four pixels'
  // twelve channels in three full vectors, so no lane of the encode is
  // wasted and the packed codes are the bytes as stored.
  static void ToBgr(const float lin[4][4], __m128 v[3]) {
    __m128 q[4];
    for (int i = 0; i < 4; ++i) q[i] = _mm_shuffle_ps(_mm_load_ps(lin[i]), _mm_load_ps(lin[i]), _MM_SHUFFLE(3, 0, 1, 2));  // b g r -
    const __m128 t0 = _mm_shuffle_ps(q[0], q[1], _MM_SHUFFLE(0, 0, 0, 2));  // r0 - b1 -
    v[0] = _mm_shuffle_ps(q[0], t0, _MM_SHUFFLE(2, 0, 1, 0));               // b0 g0 r0 b1
    v[1] = _mm_shuffle_ps(q[1], q[2], _MM_SHUFFLE(1, 0, 2, 1));             // g1 r1 b2 g2
    const __m128 t2 = _mm_shuffle_ps(q[2], q[3], _MM_SHUFFLE(0, 0, 2, 2));  // r2 - b3 -
    v[2] = _mm_shuffle_ps(t2, q[3], _MM_SHUFFLE(2, 1, 2, 0));               // r2 b3 g3 r3
  }

  // The BGR bytes of the kBatch radiances lin into bgr[0, 3 kBatch): 48
  // values, six Encode8 calls, three 16-byte stores.
  void EncodeBatch(const float lin[kBatch][4], std::uint8_t* bgr) const {
    static_assert(kBatch == 16);
    __m128 v[12];
    for (int g = 0; g < 4; ++g) ToBgr(lin + 4 * g, v + 3 * g);
    for (int q = 0; q < 3; ++q)
      _mm_storeu_si128(reinterpret_cast<__m128i*>(bgr + 16 * q),
                       _mm_packus_epi16(Encode8(v[4 * q], v[4 * q + 1]), Encode8(v[4 * q + 2], v[4 * q + 3])));
  }

  // One tile of the full render (bare = depth only, no shading).
  void RenderTile(const RayFrame& f, int x0, int y0, int x1, int y1, bool bare, RenderedImage& out) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    const int ss = options.supersampling;
    Batch b;
    alignas(64) float lin[kBatch][4];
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
        for (int k = 0; k < b.n; ++k) labels[col + k] = tri_shading[b.prim[k] + 1u].label;
        if (ss != 1) continue;
        for (int k = b.n; k < kBatch; ++k) b.prim[k] = kNoHit;
        ShadeBatch(b, lin);
        std::uint8_t codes[3 * kBatch];
        EncodeBatch(lin, codes);
        std::memcpy(bgr + 3 * col, codes, 3 * static_cast<std::size_t>(b.n));
      }
    }
    if (bare || ss == 1) return;
    // Supersampled rgb: ss x ss rays per pixel on a regular grid, summed in
    // a fixed order in linear space, then encoded.
    const __m128 inv = _mm_set1_ps(1.0f / static_cast<float>(ss * ss));
    for (int row = y0; row < y1; ++row) {
      std::uint8_t* bgr = out.rgb.ptr<std::uint8_t>(row);
      for (int col = x0; col < x1; ++col) {
        __m128 sum = _mm_setzero_ps();
        for (int a = 0; a < ss; ++a) {
          b.n = ss;
          for (int k = 0; k < kBatch; ++k) {
            const int kk = k < ss ? k : 0;
            b.u[k] = static_cast<float>(col) + (static_cast<float>(kk) + 0.5f) / static_cast<float>(ss);
            b.v[k] = static_cast<float>(row) + (static_cast<float>(a) + 0.5f) / static_cast<float>(ss);
          }
          Trace(f, &ctx, b);
          for (int k = b.n; k < kBatch; ++k) b.prim[k] = kNoHit;
          ShadeBatch(b, lin);
          for (int k = 0; k < ss; ++k) sum = _mm_add_ps(sum, _mm_load_ps(lin[k]));
        }
        const __m128 x = _mm_mul_ps(sum, inv);
        const __m128i code = Encode8(_mm_shuffle_ps(x, x, _MM_SHUFFLE(3, 0, 1, 2)), _mm_setzero_ps());  // b g r -
        std::uint8_t* px = bgr + 3 * col;
        px[0] = static_cast<std::uint8_t>(_mm_extract_epi16(code, 0));
        px[1] = static_cast<std::uint8_t>(_mm_extract_epi16(code, 1));
        px[2] = static_cast<std::uint8_t>(_mm_extract_epi16(code, 2));
      }
    }
  }

  void RenderAll(const PinholeIntrinsics& K, const Isometry3& T_world_camera, bool bare, RenderedImage& out) const {
    const RayFrame f(K, T_world_camera);
    // Tiles are bands of whole rows, so two threads never write into the
    // same cache line except where one band's last row meets the next's.
    // The pool hands out tiles; each pixel's value does not depend on who renders it.
    const int tiles = (K.height + kBandRows - 1) / kBandRows;
    pool->ParallelFor(
        tiles, [&](int t) { RenderTile(f, 0, t * kBandRows, K.width, std::min(K.height, (t + 1) * kBandRows), bare, out); }, options.threads);
  }
};

EmbreeRenderer::EmbreeRenderer(const World& world, const RenderOptions& options, EmbreeQuery query, ThreadPool* pool)
    : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("render options", why);
  render_detail::CheckWorldForRendering(world);
  impl_->options = options;
  impl_->query = query;
  if (!pool) impl_->own_pool = std::make_unique<ThreadPool>(options.threads);
  impl_->pool = pool ? pool : impl_->own_pool.get();
  impl_->camera_space = render_detail::CameraSpace::Of(world);
  impl_->atlas = TextureAtlas::Build(world.materials, impl_->srgb);
  const Mesh& mesh = world.mesh;
  TriangleShading nothing{{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, kLabelNothing};  // footprint: texels 0 and 1 of the atlas, in bounds
  const std::uint32_t nothing_stride = 1;
  std::memcpy(nothing.q2 + 2, &nothing_stride, sizeof nothing_stride);
  impl_->tri_shading.push_back(nothing);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3f n = render_detail::TriangleNormal(mesh, t);
    const TextureAtlas::Entry& e = impl_->atlas.entries[mesh.materials[t]];
    const std::array<Eigen::Vector2f, 3> st = render_detail::TriangleTexelCoords(impl_->atlas, mesh, t);
    const std::uint32_t ints[3] = {e.offset, static_cast<std::uint32_t>(e.stride), static_cast<std::uint32_t>((e.width - 1) | (e.height - 1) << 16)};
    TriangleShading s{{n.x(), n.y(), n.z(), st[0].x()}, {st[1].x(), st[2].x(), st[0].y(), st[1].y()}, {st[2].y(), 0, 0, 0}, mesh.labels[t]};
    std::memcpy(s.q2 + 1, ints, sizeof ints);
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
  render_detail::CheckCamera(impl_->camera_space, K, T_world_camera);
  RenderedImage out;
  out.rgb = cv::Mat(K.height, K.width, CV_8UC3);
  out.depth = cv::Mat(K.height, K.width, CV_32FC1);
  out.labels = cv::Mat(K.height, K.width, CV_16UC1);
  impl_->RenderAll(K, T_world_camera, false, out);
  return out;
}

cv::Mat EmbreeRenderer::CastPrimaryRays(const PinholeIntrinsics& K, const Isometry3& T_world_camera) {
  render_detail::CheckCamera(impl_->camera_space, K, T_world_camera);
  RenderedImage out;
  out.depth = cv::Mat(K.height, K.width, CV_32FC1);
  impl_->RenderAll(K, T_world_camera, true, out);
  return out.depth;
}

}  // namespace hallway
