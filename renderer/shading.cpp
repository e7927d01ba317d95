#include "renderer/shading.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>
#include <string>

#include <sys/mman.h>

#include "engine/core/error.h"

namespace hallway::render_detail {

template <typename T>
T* HugePageAllocator<T>::allocate(std::size_t n) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  const std::size_t bytes = (n * sizeof(T) + kHuge - 1) / kHuge * kHuge;
  void* p = std::aligned_alloc(kHuge, bytes);
  if (!p) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without huge pages it is just slower
  return static_cast<T*>(p);
}
template struct HugePageAllocator<float>;

namespace {
double SrgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
}  // namespace

SrgbTables::SrgbTables() {
  for (int k = 0; k < 256; ++k) decode[k] = static_cast<float>(SrgbToLinear(k / 255.0));
  for (int k = 0; k < 256; ++k) texel[k] = static_cast<float>(Eigen::half(decode[k]));
  for (int k = 0; k < 255; ++k) thresholds[k] = static_cast<float>(SrgbToLinear((k + 0.5) / 255.0));
  buckets.resize(kBuckets);
  for (std::uint32_t b = 0; b < buckets.size(); ++b) {
    float lowest;
    const std::uint32_t bits = b << kBucketShift;
    std::memcpy(&lowest, &bits, sizeof lowest);
    const std::uint32_t code = EncodeBySearch(lowest);
    // A bucket must hold at most one threshold for Encode to be exact.
    const std::uint32_t last_bits = bits + kLowMask;
    float last;
    std::memcpy(&last, &last_bits, sizeof last);
    HALLWAY_CHECK(EncodeBySearch(last) <= code + 1) << "sRGB bucket " << b << " holds two thresholds";
    buckets[b] = code << 16 | kLowMask;
  }
  for (const float x : thresholds) {
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    buckets[bits >> kBucketShift] = (buckets[bits >> kBucketShift] & ~0xFFFFu) | (bits & kLowMask);
  }
}

TextureAtlas TextureAtlas::Build(const std::vector<Material>& materials, const SrgbTables& srgb) {
  TextureAtlas atlas;
  std::size_t texels = 0;
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const Material& m = materials[i];
    const std::string where = "world.materials[" + std::to_string(i) + "] (" + m.name + ")";
    const Texture& t = m.albedo;
    if (t.width <= 0 || t.height <= 0) ThrowInputError(where, "albedo texture is empty");
    if (t.width > 16384 || t.height > 16384) ThrowInputError(where, "albedo texture larger than 16384 texels a side");
    if ((t.width & (t.width - 1)) != 0 || (t.height & (t.height - 1)) != 0) ThrowInputError(where, "albedo texture size is not a power of two");
    if (t.rgb.size() != static_cast<std::size_t>(t.width) * t.height * 3)
      ThrowInputError(where, "albedo texture has " + std::to_string(t.rgb.size()) + " bytes, expected width * height * 3");
    if (!(std::isfinite(m.tile_size_m[0]) && std::isfinite(m.tile_size_m[1]) && m.tile_size_m[0] > 0 && m.tile_size_m[1] > 0))
      ThrowInputError(where, "tile_size_m must be finite and > 0");
    Entry e;
    e.offset = static_cast<std::uint32_t>(texels);
    e.width = t.width;
    e.height = t.height;
    e.stride = t.width + 1;
    e.texels_per_u = static_cast<float>(t.width / static_cast<double>(m.tile_size_m[0]));
    e.texels_per_v = static_cast<float>(t.height / static_cast<double>(m.tile_size_m[1]));
    atlas.entries.push_back(e);
    texels += static_cast<std::size_t>(e.stride) * (t.height + 1);
    if (texels > (1u << 27)) ThrowInputError(where, "textures exceed 2^27 texels in total");
  }
  atlas.linear.resize(texels * 4);
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const Texture& t = materials[i].albedo;
    const Entry& e = atlas.entries[i];
    for (int y = 0; y <= t.height; ++y) {
      float* dst = atlas.linear.data() + (e.offset + static_cast<std::size_t>(y) * e.stride) * 4;
      const std::uint8_t* src = t.rgb.data() + static_cast<std::size_t>(y % t.height) * t.width * 3;
      for (int x = 0; x <= t.width; ++x) {
        const std::uint8_t* texel = src + (x % t.width) * 3;
        for (int c = 0; c < 3; ++c) dst[4 * x + c] = srgb.texel[texel[c]];
        dst[4 * x + 3] = 0.0f;
      }
    }
  }
  return atlas;
}

Eigen::Vector3f TriangleNormal(const Mesh& mesh, std::size_t t) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const std::uint32_t v : mesh.triangles[t]) sum += mesh.normals[v].cast<double>();
  return sum.normalized().cast<float>();
}

}  // namespace hallway::render_detail
