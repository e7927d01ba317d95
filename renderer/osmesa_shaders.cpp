#include "renderer/osmesa_shaders.h"

#include <cstdio>

#include "renderer/shading.h"

namespace hallway::render_detail {

namespace {
// A float literal that reads back to exactly the same float.
std::string Literal(float x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(x));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}
}  // namespace

std::string VertexShaderSource() {
  std::string s = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_st;
layout(location = 3) in uint a_label;
layout(location = 4) in ivec4 a_texture;
uniform mat4 u_camera_from_world;  // T_camera_world, OpenCV camera frame
uniform vec4 u_proj;               // 2 fx / W, 2 cx / W - 1, 2 fy / H, 2 cy / H - 1
uniform vec2 u_depth;              // (a, b): clip z = a * z + b
out vec3 v_p_world;
flat out vec3 v_n_world;
out vec2 v_st;
out float v_z;
flat out uint v_label;
flat out ivec4 v_texture;
void main() {
  vec4 pc = u_camera_from_world * vec4(a_position, 1.0);
  // Image row 0 goes to framebuffer row 0, so glReadPixels returns rows in
  // image order; u = fx x / z + cx maps to NDC 2 u / W - 1.
  gl_Position = vec4(u_proj.x * pc.x + u_proj.y * pc.z, u_proj.z * pc.y + u_proj.w * pc.z, u_depth.x * pc.z + u_depth.y, pc.z);
  v_p_world = a_position;
  v_n_world = a_normal;
  v_st = a_st;
  v_z = pc.z;
  v_label = a_label;
  v_texture = a_texture;
}
)";
  return s;
}

std::string FragmentShaderSource(bool linear_rgb) {
  std::string s = "#version 330 core\n#define BUCKET_SHIFT " + std::to_string(SrgbTables::kBucketShift) +
                  "u\n#define LOW_MASK " + std::to_string(SrgbTables::kLowMask) + "u\n#define LAST_BUCKET " +
                  std::to_string(SrgbTables::kBuckets - 1) + "u\n";
  s += "const float kAmbient = " + Literal(kAmbient) + ";\n";
  s += "const float kLampGain = " + Literal(kLampGain) + ";\n";
  s += "const float kInvLampRange2 = " + Literal(1.0f / (kLampRange * kLampRange)) + ";\n";
  s += "const float kOverheadGain = " + Literal(kOverheadGain) + ";\n";
  s += R"(
in vec3 v_p_world;
flat in vec3 v_n_world;  // the triangle's unit normal
in vec2 v_st;            // texel coordinates
in float v_z;
flat in uint v_label;
flat in ivec4 v_texture;  // the material's texture in the atlas: offset, width - 1, height - 1, stride (width + 1: padded rows)
uniform vec3 u_camera_world;
uniform samplerBuffer u_atlas;         // TextureAtlas::linear (RGBA16F: SrgbTables::texel's values, exactly)
uniform usamplerBuffer u_buckets;      // SrgbTables::buckets (R32UI)
)";
  if (linear_rgb) {
    s += "layout(location = 0) out vec4 o_linear;\n";
  } else {
    s += "layout(location = 0) out uvec4 o_code;\nlayout(location = 1) out uint o_label;\nlayout(location = 2) out float o_depth;\n";
  }
  s += R"(
vec3 Texel(int index) {
  return texelFetch(u_atlas, index).rgb;
}

// Mirrors SampleAlbedo and FootprintIndex in renderer/shading.h.
// s, t > 0 and below 2^23 (TriangleTexelCoords): the truncation is the floor.
vec3 SampleAlbedo(ivec4 lay, float s, float t) {
  int xi = int(s);
  int yi = int(t);
  float fs = s - float(xi);
  float ft = t - float(yi);
  // Power-of-two sizes and two's complement ints: the mask is the
  // non-negative remainder (repeat wrapping); the padded column and row
  // make x0 + 1 and y0 + 1 need no wrap.
  int i00 = lay.x + (yi & lay.z) * lay.w + (xi & lay.y);
  vec3 a = Texel(i00);
  vec3 b = Texel(i00 + 1);
  vec3 c = Texel(i00 + lay.w);
  vec3 d = Texel(i00 + lay.w + 1);
  vec3 top = a + (b - a) * fs;
  vec3 bottom = c + (d - c) * fs;
  return top + (bottom - top) * ft;
}

// Mirrors ShadeLinear in renderer/shading.h.
vec3 ShadeLinear(vec3 albedo, vec3 p, vec3 n, vec3 c) {
  float lx = c.x - p.x;
  float ly = c.y - p.y;
  float lz = c.z - p.z;
  float d2 = lx * lx + ly * ly + lz * lz;
  float n_dot_l = n.x * lx + n.y * ly + n.z * lz;
  float lamp = kLampGain * max(0.0, n_dot_l) / (sqrt(d2) * (1.0 + d2 * kInvLampRange2));
  float overhead = kOverheadGain * max(0.0, n.z);
  float light = kAmbient + lamp + overhead;
  return albedo * light;
}

// Mirrors SrgbTables::Encode (equal to the binary search over the
// thresholds for every float), without branches: x <= 0 and NaN take bucket
// 0 (code 0, no threshold), x >= 1 a bucket of code 255 with no threshold
// (the table runs to 2.0; larger values are clamped to its last bucket).
uint Encode(float x) {
  uint bits = x > 0.0 ? floatBitsToUint(x) : 0u;
  uint e = texelFetch(u_buckets, int(min(bits >> BUCKET_SHIFT, LAST_BUCKET))).r;
  return (e >> 16u) + ((bits & LOW_MASK) > (e & 0xFFFFu) ? 1u : 0u);
}

void main() {
  vec3 albedo = SampleAlbedo(v_texture, v_st.x, v_st.y);
  vec3 lin = ShadeLinear(albedo, v_p_world, v_n_world, u_camera_world);
)";
  if (linear_rgb) {
    s += "  o_linear = vec4(lin, 1.0);\n}\n";
  } else {
    s += "  o_code = uvec4(Encode(lin.r), Encode(lin.g), Encode(lin.b), 255u);\n  o_label = v_label;\n  o_depth = v_z;\n}\n";
  }
  return s;
}

}  // namespace hallway::render_detail
