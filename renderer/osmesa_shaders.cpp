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
layout(location = 2) in vec2 a_uv;
layout(location = 3) in uint a_label;
layout(location = 4) in uint a_material;
uniform mat4 u_camera_from_world;  // T_camera_world, OpenCV camera frame
uniform vec4 u_proj;               // 2 fx / W, 2 cx / W - 1, 2 fy / H, 2 cy / H - 1
uniform vec2 u_depth;              // (a, b): clip z = a * z + b
out vec3 v_p_world;
out vec3 v_n_world;
out vec2 v_uv;
out float v_z;
flat out uint v_label;
flat out uint v_material;
void main() {
  vec4 pc = u_camera_from_world * vec4(a_position, 1.0);
  // Image row 0 goes to framebuffer row 0, so glReadPixels returns rows in
  // image order; u = fx x / z + cx maps to NDC 2 u / W - 1.
  gl_Position = vec4(u_proj.x * pc.x + u_proj.y * pc.z, u_proj.z * pc.y + u_proj.w * pc.z, u_depth.x * pc.z + u_depth.y, pc.z);
  v_p_world = a_position;
  v_n_world = a_normal;
  v_uv = a_uv;
  v_z = pc.z;
  v_label = a_label;
  v_material = a_material;
}
)";
  return s;
}

std::string FragmentShaderSource(int materials, bool linear_rgb) {
  std::string s = "#version 330 core\n#define NUM_MATERIALS " + std::to_string(materials) + "\n#define BUCKET_SHIFT " + std::to_string(SrgbTables::kBucketShift) + "u\n";
  s += "const float kAmbient = " + Literal(kAmbient) + ";\n";
  s += "const float kLampGain = " + Literal(kLampGain) + ";\n";
  s += "const float kInvLampRange2 = " + Literal(1.0f / (kLampRange * kLampRange)) + ";\n";
  s += "const float kOverheadGain = " + Literal(kOverheadGain) + ";\n";
  s += R"(
in vec3 v_p_world;
in vec3 v_n_world;
in vec2 v_uv;
in float v_z;
flat in uint v_label;
flat in uint v_material;
uniform vec3 u_camera_world;
uniform samplerBuffer u_atlas;         // every texture, texels already decoded to linear (RGBA32F, the decode table's values)
uniform usamplerBuffer u_buckets;      // SrgbTables::bucket_code (R8UI)
uniform float u_thresholds[255];       // linear value where code k becomes k + 1
uniform ivec4 u_mat_layout[NUM_MATERIALS];  // offset, width, height, width - 1 for a power-of-two width and height, else -1
uniform ivec2 u_mat_wrap[NUM_MATERIALS];    // multiples of width, height >= 2^24
uniform vec2 u_mat_scale[NUM_MATERIALS];    // texels per metre in u, v
)";
  if (linear_rgb) {
    s += "layout(location = 0) out vec4 o_linear;\n";
  } else {
    s += "layout(location = 0) out uvec4 o_code;\nlayout(location = 1) out uint o_label;\nlayout(location = 2) out float o_depth;\n";
  }
  s += R"(
vec3 Texel(int base, int width, int x, int y) {
  return texelFetch(u_atlas, base + y * width + x).rgb;
}

// Mirrors SampleAlbedo in renderer/shading.cpp.
vec3 SampleAlbedo(int m, float u, float v) {
  ivec4 lay = u_mat_layout[m];
  float s = u * u_mat_scale[m].x - 0.5;
  float t = v * u_mat_scale[m].y - 0.5;
  float s0 = floor(s);
  float t0 = floor(t);
  float fs = s - s0;
  float ft = t - t0;
  int xi = int(clamp(s0, -16777216.0, 16777216.0)) + u_mat_wrap[m].x;
  int yi = int(clamp(t0, -16777216.0, 16777216.0)) + u_mat_wrap[m].y;
  // xi, yi >= 0, so a mask equals % for power-of-two sizes.
  int x0 = lay.w >= 0 ? (xi & lay.w) : xi % lay.y;
  int y0 = lay.w >= 0 ? (yi & (lay.z - 1)) : yi % lay.z;
  int x1 = x0 + 1 == lay.y ? 0 : x0 + 1;
  int y1 = y0 + 1 == lay.z ? 0 : y0 + 1;
  vec3 a = Texel(lay.x, lay.y, x0, y0);
  vec3 b = Texel(lay.x, lay.y, x1, y0);
  vec3 c = Texel(lay.x, lay.y, x0, y1);
  vec3 d = Texel(lay.x, lay.y, x1, y1);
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
  float inv_d = 1.0 / sqrt(d2);
  float cos_l = max(0.0, (n.x * lx + n.y * ly + n.z * lz) * inv_d);
  float lamp = kLampGain * cos_l / (1.0 + d2 * kInvLampRange2);
  float overhead = kOverheadGain * max(0.0, n.z);
  float light = kAmbient + lamp + overhead;
  return albedo * light;
}

// Mirrors SrgbTables::Encode (equal to the binary search over the
// thresholds for every float).
uint Encode(float x) {
  if (!(x > 0.0)) return 0u;
  if (x >= 1.0) return 255u;
  uint lo = texelFetch(u_buckets, int(floatBitsToUint(x) >> BUCKET_SHIFT)).r;
  return lo == 255u ? lo : lo + (u_thresholds[lo] < x ? 1u : 0u);
}

void main() {
  vec3 n = v_n_world * (1.0 / sqrt(dot(v_n_world, v_n_world)));
  vec3 albedo = SampleAlbedo(int(v_material), v_uv.x, v_uv.y);
  vec3 lin = ShadeLinear(albedo, v_p_world, n, u_camera_world);
)";
  if (linear_rgb) {
    s += "  o_linear = vec4(lin, 1.0);\n}\n";
  } else {
    s += "  o_code = uvec4(Encode(lin.r), Encode(lin.g), Encode(lin.b), 255u);\n  o_label = v_label;\n  o_depth = v_z;\n}\n";
  }
  return s;
}

}  // namespace hallway::render_detail
