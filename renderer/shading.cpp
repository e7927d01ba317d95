#include "renderer/shading.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/error.h"

namespace hallway::render_detail {

namespace {
double SrgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
}  // namespace

SrgbTables::SrgbTables() {
  for (int k = 0; k < 256; ++k) decode[k] = static_cast<float>(SrgbToLinear(k / 255.0));
  for (int k = 0; k < 255; ++k) thresholds[k] = static_cast<float>(SrgbToLinear((k + 0.5) / 255.0));
}

TextureAtlas TextureAtlas::Build(const std::vector<Material>& materials) {
  TextureAtlas atlas;
  std::size_t texels = 0;
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const Material& m = materials[i];
    const std::string where = "world.materials[" + std::to_string(i) + "] (" + m.name + ")";
    const Texture& t = m.albedo;
    if (t.width <= 0 || t.height <= 0) ThrowInputError(where, "albedo texture is empty");
    if (t.width > 16384 || t.height > 16384) ThrowInputError(where, "albedo texture larger than 16384 texels a side");
    if (t.rgb.size() != static_cast<std::size_t>(t.width) * t.height * 3)
      ThrowInputError(where, "albedo texture has " + std::to_string(t.rgb.size()) + " bytes, expected width * height * 3");
    if (!(std::isfinite(m.tile_size_m[0]) && std::isfinite(m.tile_size_m[1]) && m.tile_size_m[0] > 0 && m.tile_size_m[1] > 0))
      ThrowInputError(where, "tile_size_m must be finite and > 0");
    Entry e;
    e.offset = static_cast<std::uint32_t>(texels);
    e.width = t.width;
    e.height = t.height;
    e.texels_per_u = static_cast<float>(t.width / static_cast<double>(m.tile_size_m[0]));
    e.texels_per_v = static_cast<float>(t.height / static_cast<double>(m.tile_size_m[1]));
    e.wrap_u = t.width * ((16777216 + t.width - 1) / t.width);
    e.wrap_v = t.height * ((16777216 + t.height - 1) / t.height);
    atlas.entries.push_back(e);
    texels += static_cast<std::size_t>(t.width) * t.height;
    if (texels > (1u << 27)) ThrowInputError(where, "textures exceed 2^27 texels in total");
  }
  atlas.rgba.resize(texels * 4);
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const Texture& t = materials[i].albedo;
    std::uint8_t* dst = atlas.rgba.data() + static_cast<std::size_t>(atlas.entries[i].offset) * 4;
    for (std::size_t k = 0, n = static_cast<std::size_t>(t.width) * t.height; k < n; ++k) {
      dst[4 * k + 0] = t.rgb[3 * k + 0];
      dst[4 * k + 1] = t.rgb[3 * k + 1];
      dst[4 * k + 2] = t.rgb[3 * k + 2];
      dst[4 * k + 3] = 255;
    }
  }
  return atlas;
}

Eigen::Vector3f SampleAlbedo(const TextureAtlas& atlas, const SrgbTables& srgb, int m, float u, float v) {
  const TextureAtlas::Entry& e = atlas.entries[m];
  // Texel coordinates with texel centres at integers.
  const float s = u * e.texels_per_u - 0.5f;
  const float t = v * e.texels_per_v - 0.5f;
  const float s0 = std::floor(s);
  const float t0 = std::floor(t);
  const float fs = s - s0;
  const float ft = t - t0;
  // Repeat wrapping: |s0|, |t0| <= 2^24 after clamping, so adding a
  // positive multiple of the size >= 2^24 makes the remainder well defined.
  const int x0 = (static_cast<int>(std::clamp(s0, -16777216.0f, 16777216.0f)) + e.wrap_u) % e.width;
  const int y0 = (static_cast<int>(std::clamp(t0, -16777216.0f, 16777216.0f)) + e.wrap_v) % e.height;
  const int x1 = x0 + 1 == e.width ? 0 : x0 + 1;
  const int y1 = y0 + 1 == e.height ? 0 : y0 + 1;
  const std::uint8_t* base = atlas.rgba.data() + static_cast<std::size_t>(e.offset) * 4;
  const std::uint8_t* c00 = base + (static_cast<std::size_t>(y0) * e.width + x0) * 4;
  const std::uint8_t* c10 = base + (static_cast<std::size_t>(y0) * e.width + x1) * 4;
  const std::uint8_t* c01 = base + (static_cast<std::size_t>(y1) * e.width + x0) * 4;
  const std::uint8_t* c11 = base + (static_cast<std::size_t>(y1) * e.width + x1) * 4;
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const float a = srgb.decode[c00[c]];
    const float b = srgb.decode[c10[c]];
    const float cc = srgb.decode[c01[c]];
    const float d = srgb.decode[c11[c]];
    const float top = a + (b - a) * fs;
    const float bottom = cc + (d - cc) * fs;
    out[c] = top + (bottom - top) * ft;
  }
  return out;
}

}  // namespace hallway::render_detail
