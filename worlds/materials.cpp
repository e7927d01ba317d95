#include "worlds/materials.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace hallway {
namespace {

// Sub-streams of Stream::kMaterials. Part of the determinism contract:
// never renumber, only append.
constexpr std::uint64_t kFloorStream = 1;
constexpr std::uint64_t kCeilingStream = 2;
constexpr std::uint64_t kPaintStream = 10;      // + variant
constexpr std::uint64_t kBaseboardStream = 20;
constexpr std::uint64_t kDoorStream = 30;       // + variant
constexpr std::uint64_t kPosterStream = 40;     // + variant
constexpr std::uint64_t kWallPaintStream = 1ULL << 40;  // + wall id
constexpr std::uint64_t kSegmentStream = 1ULL << 41;    // + (wall id << 16 | segment)

constexpr int kPaintVariants = 3;
constexpr int kDoorVariants = 3;
constexpr int kPosterVariants = 6;

// Pleasant institutional wall colours (sRGB, 0..1).
constexpr std::array<std::array<float, 3>, 8> kPaintBases{{
    {0.86f, 0.84f, 0.78f},  // warm white
    {0.80f, 0.78f, 0.70f},  // beige
    {0.72f, 0.80f, 0.74f},  // pale green
    {0.70f, 0.77f, 0.84f},  // pale blue
    {0.78f, 0.78f, 0.78f},  // light grey
    {0.86f, 0.80f, 0.66f},  // cream
    {0.82f, 0.72f, 0.68f},  // salmon
    {0.66f, 0.70f, 0.72f},  // cool grey
}};
constexpr std::array<std::array<float, 3>, 4> kDoorBases{{
    {0.55f, 0.36f, 0.20f},  // oak
    {0.40f, 0.25f, 0.14f},  // walnut
    {0.30f, 0.38f, 0.52f},  // painted blue
    {0.62f, 0.62f, 0.60f},  // grey metal
}};

std::array<float, 3> Jitter(const std::array<float, 3>& base, Rng& rng, double amount) {
  std::array<float, 3> out{};
  const double shade = rng.Uniform(-amount, amount);
  for (int c = 0; c < 3; ++c) {
    out[c] = static_cast<float>(std::clamp(base[c] + shade + rng.Uniform(-amount, amount) * 0.5, 0.0, 1.0));
  }
  return out;
}

MaterialRecipe Recipe(MaterialKind kind, std::string name, std::uint64_t seed, std::uint64_t sub_stream,
                      double richness, int width, int height, std::array<float, 2> tile) {
  MaterialRecipe r;
  r.kind = kind;
  r.name = std::move(name);
  r.seed = seed;
  r.sub_stream = sub_stream;
  r.richness = richness;
  r.width = width;
  r.height = height;
  r.tile_size_m = tile;
  return r;
}

}  // namespace

MaterialPlan PlanMaterials(std::uint64_t seed, const MaterialSpec& spec) {
  HALLWAY_CHECK(std::isfinite(spec.richness)) << "richness " << spec.richness;
  const double richness = std::clamp(spec.richness, 0.0, 1.0);
  const Rng root(seed, Stream::kMaterials);
  MaterialPlan plan;
  plan.richness = richness;

  {
    Rng rng = root.Fork(kFloorStream);
    MaterialRecipe r = Recipe(MaterialKind::kFloorTiles, "floor_tiles", seed, kFloorStream, richness, 256, 256,
                              {2.0f, 2.0f});
    r.base_rgb = Jitter({0.62f, 0.60f, 0.56f}, rng, 0.08);
    plan.floor = static_cast<int>(plan.recipes.size());
    plan.recipes.push_back(r);
  }
  {
    Rng rng = root.Fork(kCeilingStream);
    MaterialRecipe r = Recipe(MaterialKind::kCeiling, "ceiling", seed, kCeilingStream, richness, 256, 256,
                              {2.4f, 2.4f});
    r.base_rgb = Jitter({0.90f, 0.90f, 0.88f}, rng, 0.03);
    plan.ceiling = static_cast<int>(plan.recipes.size());
    plan.recipes.push_back(r);
  }
  for (int k = 0; k < kPaintVariants; ++k) {
    Rng rng = root.Fork(kPaintStream + k);
    MaterialRecipe r = Recipe(MaterialKind::kPaint, "paint_" + std::to_string(k), seed, kPaintStream + k, richness,
                              256, 256, {2.0f, 2.0f});
    r.base_rgb = Jitter(kPaintBases[rng.UniformInt(0, kPaintBases.size() - 1)], rng, 0.03);
    plan.paints.push_back(static_cast<int>(plan.recipes.size()));
    plan.recipes.push_back(r);
  }
  if (richness <= 0.0) return plan;  // bare walls: no baseboards, doors or posters

  {
    Rng rng = root.Fork(kBaseboardStream);
    plan.baseboard_height = rng.Uniform(0.08, 0.14);
    MaterialRecipe r = Recipe(MaterialKind::kBaseboard, "baseboard", seed, kBaseboardStream, richness, 256, 32,
                              {1.0f, static_cast<float>(plan.baseboard_height)});
    r.base_rgb = Jitter({0.30f, 0.26f, 0.22f}, rng, 0.06);
    plan.baseboard = static_cast<int>(plan.recipes.size());
    plan.recipes.push_back(r);
  }
  for (int k = 0; k < kDoorVariants; ++k) {
    Rng rng = root.Fork(kDoorStream + k);
    DecorationKind door;
    door.width = rng.Uniform(0.8, 1.0);
    door.height = rng.Uniform(2.0, 2.1);
    door.bottom = 0.0;
    door.material = static_cast<int>(plan.recipes.size());
    MaterialRecipe r = Recipe(MaterialKind::kDoor, "door_" + std::to_string(k), seed, kDoorStream + k, richness,
                              128, 256, {static_cast<float>(door.width), static_cast<float>(door.height)});
    r.base_rgb = Jitter(kDoorBases[rng.UniformInt(0, kDoorBases.size() - 1)], rng, 0.05);
    plan.doors.push_back(door);
    plan.recipes.push_back(r);
  }
  for (int k = 0; k < kPosterVariants; ++k) {
    Rng rng = root.Fork(kPosterStream + k);
    DecorationKind poster;
    poster.width = rng.Uniform(0.4, 1.0);
    poster.height = rng.Uniform(0.4, 0.9);
    poster.bottom = rng.Uniform(1.0, 1.3);
    poster.material = static_cast<int>(plan.recipes.size());
    MaterialRecipe r = Recipe(MaterialKind::kPoster, "poster_" + std::to_string(k), seed, kPosterStream + k,
                              richness, 256, 256, {static_cast<float>(poster.width), static_cast<float>(poster.height)});
    r.base_rgb = {static_cast<float>(rng.Uniform01()), static_cast<float>(rng.Uniform01()),
                  static_cast<float>(rng.Uniform01())};
    plan.posters.push_back(poster);
    plan.recipes.push_back(r);
  }
  return plan;
}

int PaintOfWall(const MaterialPlan& plan, std::uint64_t seed, int wall_id) {
  HALLWAY_CHECK(!plan.paints.empty());
  Rng rng = Rng(seed, Stream::kMaterials).Fork(kWallPaintStream + static_cast<std::uint32_t>(wall_id));
  return plan.paints[rng.UniformInt(0, static_cast<std::int64_t>(plan.paints.size()) - 1)];
}

std::vector<WallDecoration> PlaceDecorations(const MaterialPlan& plan, std::uint64_t seed, int wall_id,
                                             int segment_index, double length, double height) {
  std::vector<WallDecoration> out;
  if (plan.richness <= 0.0 || (plan.doors.empty() && plan.posters.empty())) return out;
  constexpr double kEndMargin = 0.2;  // keep clear of corners
  constexpr double kTopMargin = 0.05;
  const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(wall_id)) << 16) |
                            static_cast<std::uint64_t>(segment_index & 0xffff);
  Rng rng = Rng(seed, Stream::kMaterials).Fork(kSegmentStream + key);
  const double p_door = 0.22 * plan.richness;
  const double p_poster = 0.40 * plan.richness;
  double u = kEndMargin + rng.Uniform(0.0, 1.0);
  while (u < length - kEndMargin) {
    const double pick = rng.Uniform01();
    const DecorationKind* kind = nullptr;
    if (pick < p_door && !plan.doors.empty()) {
      kind = &plan.doors[rng.UniformInt(0, static_cast<std::int64_t>(plan.doors.size()) - 1)];
    } else if (pick < p_door + p_poster && !plan.posters.empty()) {
      kind = &plan.posters[rng.UniformInt(0, static_cast<std::int64_t>(plan.posters.size()) - 1)];
    }
    if (kind == nullptr) {
      u += rng.Uniform(0.5, 2.0);  // bare stretch of wall
      continue;
    }
    const double top = std::min(kind->bottom + kind->height, height - kTopMargin);
    if (u + kind->width <= length - kEndMargin && top - kind->bottom > 0.2) {
      out.push_back({kind->material, u, u + kind->width, kind->bottom, top});
      u += kind->width;
    }
    u += rng.Uniform(0.3, 1.2);
  }
  return out;
}

std::vector<Material> BakeMaterials(const MaterialPlan& plan) {
  std::vector<Material> materials;
  materials.reserve(plan.recipes.size());
  for (const MaterialRecipe& recipe : plan.recipes) materials.push_back(BakeMaterial(recipe));
  return materials;
}

std::array<float, 3> MeanColour(const Texture& texture) {
  std::array<double, 3> sum{0.0, 0.0, 0.0};
  const std::size_t n = static_cast<std::size_t>(texture.width) * texture.height;
  for (std::size_t k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) sum[c] += texture.rgb[3 * k + c];
  }
  std::array<float, 3> mean{};
  for (int c = 0; c < 3; ++c) mean[c] = n > 0 ? static_cast<float>(sum[c] / n) : 0.0f;
  return mean;
}

}  // namespace hallway
