#pragma once
// GLSL 3.30 sources of the OSMesa backend: a mirror of renderer/shading.h
// (same constants, same operations in the same order).

#include <string>

namespace hallway::render_detail {

// Transforms to the OpenCV camera frame and projects with the pinhole
// intrinsics (clip z = a z + b from the u_depth uniform, so the caller picks
// reversed z or the classic mapping).
std::string VertexShaderSource();

// Shades with the texture each triangle carries. linear_rgb = false writes
// sRGB codes, labels and z-depth to attachments 0, 1, 2; true writes only
// linear rgb (the supersampling pass).
std::string FragmentShaderSource(bool linear_rgb);

}  // namespace hallway::render_detail
