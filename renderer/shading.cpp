#include "renderer/shading.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "engine/core/error.h"

namespace hallway::render_detail {

namespace {
double SrgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
}  // namespace

SrgbTables::SrgbTables() {
  for (int k = 0; k < 256; ++k) decode[k] = static_cast<float>(SrgbToLinear(k / 255.0));
  for (int k = 0; k < 255; ++k) thresholds[k] = static_cast<float>(SrgbToLinear((k + 0.5) / 255.0));
  const std::uint32_t one = 0x3F800000u;  // bits of 1.0f
  bucket_code.resize((one >> kBucketShift) + 1);
  for (std::uint32_t b = 0; b < bucket_code.size(); ++b) {
    float lowest;
    const std::uint32_t bits = b << kBucketShift;
    std::memcpy(&lowest, &bits, sizeof lowest);
    bucket_code[b] = EncodeBySearch(lowest);
    // A bucket must hold at most one threshold for Encode to be exact.
    const std::uint32_t last_bits = bits + (1u << kBucketShift) - 1;
    float last;
    std::memcpy(&last, &last_bits, sizeof last);
    HALLWAY_CHECK(b == bucket_code.size() - 1 || EncodeBySearch(last) <= bucket_code[b] + 1) << "sRGB bucket " << b << " holds two thresholds";
  }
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
    e.mask_u = (t.width & (t.width - 1)) == 0 ? t.width - 1 : -1;
    e.mask_v = (t.height & (t.height - 1)) == 0 ? t.height - 1 : -1;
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

}  // namespace hallway::render_detail
