// Texture baking for the procedural materials (worlds/materials.h). Every
// pattern tiles seamlessly: noise lattices are periodic over the texture.
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/error.h"
#include "worlds/materials.h"

namespace hallway {
namespace {

using Rgb = std::array<float, 3>;

bool IsPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

// Fractal value noise on periodic lattices over a width x height texture:
// octave o has (cells_x << o) x (cells_y << o) random lattice values,
// smoothstep-interpolated at texel centres and halved in weight per octave.
// Precomputed as an image with separable per-column / per-row tables, so a
// texel costs a few lookups. Values in [0, 1].
class Fbm {
 public:
  Fbm(const Rng& rng, int cells_x, int cells_y, int octaves, int width, int height)
      : width_(width), value_(static_cast<std::size_t>(width) * height, 0.0f) {
    double total_weight = 0.0, weight = 1.0;
    for (int o = 0; o < octaves; ++o) {
      const int cx = cells_x << o, cy = cells_y << o;
      Rng lattice_rng = rng.Fork(o);
      std::vector<float> lattice(static_cast<std::size_t>(cx) * cy);
      for (float& v : lattice) v = static_cast<float>(lattice_rng.Uniform01());
      const std::vector<Axis> xs = AxisTable(cx, width), ys = AxisTable(cy, height);
      for (int y = 0; y < height; ++y) {
        const float* row_a = &lattice[static_cast<std::size_t>(ys[y].a) * cx];
        const float* row_b = &lattice[static_cast<std::size_t>(ys[y].b) * cx];
        const float ty = ys[y].t;
        float* out = &value_[static_cast<std::size_t>(y) * width];
        for (int x = 0; x < width; ++x) {
          const Axis& ax = xs[x];
          const float top = row_a[ax.a] + ax.t * (row_a[ax.b] - row_a[ax.a]);
          const float bottom = row_b[ax.a] + ax.t * (row_b[ax.b] - row_b[ax.a]);
          out[x] += static_cast<float>(weight) * (top + ty * (bottom - top));
        }
      }
      total_weight += weight;
      weight *= 0.5;
    }
    const float inv = static_cast<float>(1.0 / total_weight);
    for (float& v : value_) v *= inv;
  }
  double At(int x, int y) const { return value_[static_cast<std::size_t>(y) * width_ + x]; }

 private:
  struct Axis {
    int a = 0, b = 0;  // lattice cells either side
    float t = 0.0f;    // smoothstep weight of b
  };
  static std::vector<Axis> AxisTable(int cells, int texels) {
    std::vector<Axis> table(texels);
    const double s = static_cast<double>(cells) / texels;
    for (int i = 0; i < texels; ++i) {
      const double f = (i + 0.5) * s;
      const int c = static_cast<int>(f);
      const double t = f - c;
      table[i] = {c % cells, (c + 1) % cells, static_cast<float>(t * t * (3.0 - 2.0 * t))};
    }
    return table;
  }
  int width_;
  std::vector<float> value_;
};

// Per-texel white noise in [0, 1): one 64-bit mix of a key drawn from the
// generator and the texel's index (cheaper than a full Rng draw per texel).
class WhiteNoise {
 public:
  explicit WhiteNoise(Rng rng) : key_(rng.NextU64()) {}
  float At(std::uint64_t index) const {
    std::uint64_t z = key_ + (index + 1) * 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<float>(z >> 40) * 0x1.0p-24f;
  }

 private:
  std::uint64_t key_;
};

// The RGB8 texture being painted: colours in [0, 1] are clamped and rounded
// as they are written (no float copy of the image: fresh memory is costly).
class Canvas {
 public:
  Canvas(int width, int height) : width_(width), height_(height), px_(static_cast<std::size_t>(width) * height * 3) {}
  int width() const { return width_; }
  int height() const { return height_; }
  void Set(int x, int y, const Rgb& c) {
    std::uint8_t* p = &px_[(static_cast<std::size_t>(y) * width_ + x) * 3];
    for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f);
  }
  void Fill(const Rgb& c) {
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) Set(x, y, c);
    }
  }
  // Fills texels whose centre lies in [x0, x1) x [y0, y1) (texel units).
  void FillRect(double x0, double y0, double x1, double y1, const Rgb& c) {
    for (int y = std::max(0, static_cast<int>(std::ceil(y0 - 0.5))); y < height_ && y + 0.5 < y1; ++y) {
      for (int x = std::max(0, static_cast<int>(std::ceil(x0 - 0.5))); x < width_ && x + 0.5 < x1; ++x) Set(x, y, c);
    }
  }
  void FillDisc(double cx, double cy, double r, const Rgb& c) {
    for (int y = std::max(0, static_cast<int>(cy - r)); y < height_ && y <= cy + r; ++y) {
      for (int x = std::max(0, static_cast<int>(cx - r)); x < width_ && x <= cx + r; ++x) {
        const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
        if (dx * dx + dy * dy <= r * r) Set(x, y, c);
      }
    }
  }
  Texture ToTexture() && {
    Texture t;
    t.width = width_;
    t.height = height_;
    t.rgb = std::move(px_);
    return t;
  }

 private:
  int width_, height_;
  std::vector<std::uint8_t> px_;
};

Rgb Scale(const Rgb& c, double s) {
  return {static_cast<float>(c[0] * s), static_cast<float>(c[1] * s), static_cast<float>(c[2] * s)};
}
Rgb Mix(const Rgb& a, const Rgb& b, double t) {
  return {static_cast<float>(a[0] + (b[0] - a[0]) * t), static_cast<float>(a[1] + (b[1] - a[1]) * t),
          static_cast<float>(a[2] + (b[2] - a[2]) * t)};
}

// Wall paint: the base colour with roller blotches and fine speckle, both in
// proportion to richness; exactly uniform at richness 0.
void PaintWall(const MaterialRecipe& r, Rng rng, Canvas& canvas) {
  const double blotch = 0.10 * r.richness;
  const double speckle = 0.08 * r.richness;
  if (blotch <= 0.0 && speckle <= 0.0) {
    canvas.Fill(r.base_rgb);
    return;
  }
  const Fbm noise(rng.Fork(1), 4, 4, 4, canvas.width(), canvas.height());
  const WhiteNoise grain(rng.Fork(2));
  for (int y = 0; y < canvas.height(); ++y) {
    for (int x = 0; x < canvas.width(); ++x) {
      const double s = 1.0 + blotch * 2.0 * (noise.At(x, y) - 0.5) +
                       speckle * (grain.At(static_cast<std::uint64_t>(y) * canvas.width() + x) - 0.5);
      canvas.Set(x, y, Scale(r.base_rgb, s));
    }
  }
}

// Floor: 4 x 4 square tiles with grout, each tile its own shade, with
// mottling; independent of richness so the ground stays textured.
void PaintFloor(const MaterialRecipe& r, Rng rng, Canvas& canvas) {
  constexpr int kTiles = 4;
  const Fbm noise(rng.Fork(1), 8, 8, 3, canvas.width(), canvas.height());
  Rng tiles = rng.Fork(2);
  std::array<double, kTiles * kTiles> shade{};
  for (double& s : shade) s = 1.0 + tiles.Uniform(-0.10, 0.10);
  const WhiteNoise grain(rng.Fork(3));
  const Rgb grout = Scale(r.base_rgb, 0.55);
  const int tw = canvas.width() / kTiles, th = canvas.height() / kTiles;
  for (int y = 0; y < canvas.height(); ++y) {
    for (int x = 0; x < canvas.width(); ++x) {
      const int gx = x % tw, gy = y % th;
      const float g = grain.At(static_cast<std::uint64_t>(y) * canvas.width() + x);
      if (gx < 2 || gy < 2) {
        canvas.Set(x, y, Scale(grout, 1.0 + 0.1 * (g - 0.5)));
        continue;
      }
      const double s = shade[(y / th) * kTiles + x / tw] * (1.0 + 0.16 * (noise.At(x, y) - 0.5)) * (1.0 + 0.06 * (g - 0.5));
      canvas.Set(x, y, Scale(r.base_rgb, s));
    }
  }
}

// Ceiling: 4 x 4 acoustic tiles in a T-bar grid, one of them a light panel.
void PaintCeiling(const MaterialRecipe& r, Rng rng, Canvas& canvas) {
  constexpr int kTiles = 4;
  const WhiteNoise grain(rng.Fork(1));
  Rng pick = rng.Fork(2);
  const int light_x = static_cast<int>(pick.UniformInt(0, kTiles - 1));
  const int light_y = static_cast<int>(pick.UniformInt(0, kTiles - 1));
  const Rgb bar = Scale(r.base_rgb, 0.8);
  const Rgb light{1.0f, 1.0f, 0.97f};
  const int tw = canvas.width() / kTiles, th = canvas.height() / kTiles;
  for (int y = 0; y < canvas.height(); ++y) {
    for (int x = 0; x < canvas.width(); ++x) {
      const int gx = x % tw, gy = y % th;
      if (gx < 2 || gy < 2) {
        canvas.Set(x, y, bar);
      } else if (x / tw == light_x && y / th == light_y) {
        canvas.Set(x, y, (gx % 8 == 0) ? Scale(light, 0.9) : light);
      } else {
        canvas.Set(x, y, Scale(r.base_rgb, 1.0 + 0.10 * (grain.At(static_cast<std::uint64_t>(y) * canvas.width() + x) - 0.5)));
      }
    }
  }
}

// Baseboard: a dark strip with a lighter top edge and horizontal grain.
void PaintBaseboard(const MaterialRecipe& r, Rng rng, Canvas& canvas) {
  const Fbm grain(rng.Fork(1), 16, 1, 3, canvas.width(), canvas.height());
  const WhiteNoise speck(rng.Fork(2));
  for (int y = 0; y < canvas.height(); ++y) {
    for (int x = 0; x < canvas.width(); ++x) {
      double s = 1.0 + 0.25 * (grain.At(x, y) - 0.5) +
                 0.08 * (speck.At(static_cast<std::uint64_t>(y) * canvas.width() + x) - 0.5);
      if (y >= canvas.height() - 3) s *= 1.5;  // bevelled top edge catches the light
      canvas.Set(x, y, Scale(r.base_rgb, s));
    }
  }
}

// Door: frame, two recessed panels, handle, kick plate, vertical grain.
void PaintDoor(const MaterialRecipe& r, Rng rng, Canvas& canvas) {
  const int w = canvas.width(), h = canvas.height();
  const Fbm grain(rng.Fork(1), 2, 16, 3, w, h);
  const double px_per_m_x = w / static_cast<double>(r.tile_size_m[0]);
  const double px_per_m_y = h / static_cast<double>(r.tile_size_m[1]);
  const Rgb frame = Scale(r.base_rgb, 0.6);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) canvas.Set(x, y, Scale(r.base_rgb, 1.0 + 0.3 * (grain.At(x, y) - 0.5)));
  }
  const double fx = 0.05 * px_per_m_x, fy = 0.05 * px_per_m_y;  // 5 cm frame
  canvas.FillRect(0, 0, fx, h, frame);
  canvas.FillRect(w - fx, 0, w, h, frame);
  canvas.FillRect(0, h - fy, w, h, frame);
  // Recessed panels: outlines in a darker shade.
  const Rgb groove = Scale(r.base_rgb, 0.7);
  const double m = 0.12 * px_per_m_x, line = std::max(1.0, 0.015 * px_per_m_x);
  const double panels[2][2] = {{0.25, 0.95}, {1.15, 1.85}};  // v ranges in metres
  for (const auto& pv : panels) {
    const double y0 = pv[0] * px_per_m_y, y1 = pv[1] * px_per_m_y;
    canvas.FillRect(m, y0, w - m, y0 + line, groove);
    canvas.FillRect(m, y1 - line, w - m, y1, groove);
    canvas.FillRect(m, y0, m + line, y1, groove);
    canvas.FillRect(w - m - line, y0, w - m, y1, groove);
  }
  // Handle at 1.0 m, near the right edge; kick plate at the bottom.
  const Rgb metal{0.78f, 0.78f, 0.74f};
  const double hx = w - 0.14 * px_per_m_x, hy = 1.0 * px_per_m_y;
  canvas.FillRect(hx - 0.06 * px_per_m_x, hy - 0.015 * px_per_m_y, hx + 0.02 * px_per_m_x, hy + 0.015 * px_per_m_y,
                  metal);
  canvas.FillDisc(hx, hy, 0.025 * px_per_m_x, Scale(metal, 0.85));
  canvas.FillRect(fx, 0, w - fx, 0.18 * px_per_m_y, Mix(metal, r.base_rgb, 0.3));
}

// Poster: a white border around a coloured field of random shapes and a
// block of "text" lines.
void PaintPoster(const MaterialRecipe& r, Rng rng, Canvas& canvas) {
  const int w = canvas.width(), h = canvas.height();
  const Rgb paper{0.95f, 0.95f, 0.93f};
  canvas.Fill(paper);
  const double border = 0.05 * w;
  canvas.FillRect(border, border, w - border, h - border, r.base_rgb);
  Rng shapes = rng.Fork(1);
  const int n = static_cast<int>(shapes.UniformInt(3, 8));
  for (int k = 0; k < n; ++k) {
    const Rgb c{static_cast<float>(shapes.Uniform01()), static_cast<float>(shapes.Uniform01()),
                static_cast<float>(shapes.Uniform01())};
    const double cx = shapes.Uniform(border, w - border), cy = shapes.Uniform(h * 0.3, h - border);
    const double size = shapes.Uniform(0.08, 0.3) * w;
    switch (shapes.UniformInt(0, 2)) {
      case 0:
        canvas.FillDisc(cx, cy, size * 0.5, c);
        break;
      case 1:
        canvas.FillRect(std::max(border, cx - size * 0.5), std::max(border, cy - size * 0.3),
                        std::min(w - border, cx + size * 0.5), std::min(h - border, cy + size * 0.3), c);
        break;
      default:  // a band across the poster
        canvas.FillRect(border, std::max(border, cy - size * 0.1), w - border, std::min(h - border, cy + size * 0.1),
                        c);
        break;
    }
  }
  // Shapes stay inside the border.
  canvas.FillRect(0, 0, border, h, paper);
  canvas.FillRect(w - border, 0, w, h, paper);
  canvas.FillRect(0, 0, w, border, paper);
  canvas.FillRect(0, h - border, w, h, paper);
  // Text: rows of dark word blocks in the lower part (row 0 is the bottom).
  const Rgb ink = Scale(r.base_rgb, 0.15);
  Rng words = rng.Fork(2);
  for (double y = border * 2; y < h * 0.28; y += 0.045 * h) {
    double x = border * 1.6;
    while (x < w - border * 2) {
      const double len = words.Uniform(0.04, 0.14) * w;
      canvas.FillRect(x, y, std::min(x + len, w - border * 1.6), y + 0.025 * h, ink);
      x += len + 0.03 * w;
    }
  }
}

std::uint64_t Fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) h = (h ^ bytes[k]) * 0x100000001b3ULL;
  return h;
}

}  // namespace

std::uint64_t RecipeKey(const MaterialRecipe& r) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const int kind = static_cast<int>(r.kind);
  h = Fnv(h, &kind, sizeof kind);
  h = Fnv(h, r.name.data(), r.name.size());
  h = Fnv(h, &r.seed, sizeof r.seed);
  h = Fnv(h, &r.sub_stream, sizeof r.sub_stream);
  h = Fnv(h, &r.richness, sizeof r.richness);
  h = Fnv(h, &r.width, sizeof r.width);
  h = Fnv(h, &r.height, sizeof r.height);
  h = Fnv(h, r.tile_size_m.data(), sizeof r.tile_size_m);
  h = Fnv(h, r.base_rgb.data(), sizeof r.base_rgb);
  return h == 0 ? 1 : h;
}

Material BakeMaterial(const MaterialRecipe& recipe) {
  HALLWAY_CHECK(IsPowerOfTwo(recipe.width) && IsPowerOfTwo(recipe.height))
      << recipe.name << ": " << recipe.width << " x " << recipe.height;
  Rng rng = Rng(recipe.seed, Stream::kMaterials).Fork(recipe.sub_stream).Fork(0xba4e);
  Canvas canvas(recipe.width, recipe.height);
  switch (recipe.kind) {
    case MaterialKind::kPaint: PaintWall(recipe, rng, canvas); break;
    case MaterialKind::kFloorTiles: PaintFloor(recipe, rng, canvas); break;
    case MaterialKind::kCeiling: PaintCeiling(recipe, rng, canvas); break;
    case MaterialKind::kBaseboard: PaintBaseboard(recipe, rng, canvas); break;
    case MaterialKind::kDoor: PaintDoor(recipe, rng, canvas); break;
    case MaterialKind::kPoster: PaintPoster(recipe, rng, canvas); break;
  }
  Material m;
  m.name = recipe.name;
  m.albedo = std::move(canvas).ToTexture();
  m.tile_size_m = recipe.tile_size_m;
  m.bake_key = RecipeKey(recipe);
  return m;
}

}  // namespace hallway
