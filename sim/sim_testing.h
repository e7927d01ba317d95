#pragma once
// Test support for the sim tests (header only, not part of hallway::sim):
// hand-made worlds whose truth is written out by hand, and a tiny exact
// renderer of a Psm's walls (extruded to the ceiling), ground and ceiling,
// so that sequences can be written and checked without the real backends.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

#include "engine/model/psm.h"
#include "renderer/renderer.h"
#include "sim/sequence_request.h"
#include "worlds/mesh.h"
#include "worlds/world.h"

namespace hallway::simtest {

inline WallSegment Seg(Vec2 a, Vec2 b, EndpointType ta = EndpointType::kDihedral, EndpointType tb = EndpointType::kDihedral) {
  return {{a, ta}, {b, tb}};
}

// A straight corridor along +x from x = 0 to x = length, y in [-w/2, w/2];
// nodes 0 (dead end at x = 0) and 1 (dead end at x = length).
inline World CorridorWorld(double length = 20.0, double width = 2.0) {
  const double h = width / 2;
  World w;
  w.spec.layout = "corridor";
  w.spec.graph.nodes = {{0, NodeKind::kDeadEnd, {0, 0}}, {1, NodeKind::kDeadEnd, {length, 0}}};
  w.spec.graph.edges = {{0, 1, width}};
  w.free_space.regions = {Polygon2{{{0, -h}, {length, -h}, {length, h}, {0, h}}, {}}};
  w.truth.walls = {MakeWall(0, {Seg({length, -h}, {0, -h})}),   // right side (y = -h)
                   MakeWall(1, {Seg({0, h}, {length, h})}),     // left side (y = +h)
                   MakeWall(2, {Seg({0, -h}, {0, h})}),         // end wall at x = 0
                   MakeWall(3, {Seg({length, h}, {length, -h})})};  // end wall at x = length
  return w;
}

// A T: the main corridor along x from -a to a (y in [-1, 1]) and a side
// corridor up from the opening x in [-1, 1] to y = b. Nodes: 0 the T at
// the origin, 1 dead end (-a, 0), 2 dead end (a, 0), 3 dead end (0, b).
// Walls: 0 bottom (y = -1), 1 top with the opening (two segments),
// 2 end x = -a, 3 end x = a, 4 side x = -1, 5 side x = 1, 6 end y = b.
inline World TWorld(double a = 10.0, double b = 10.0) {
  World w;
  w.spec.layout = "T";
  w.spec.graph.nodes = {{0, NodeKind::kT, {0, 0}}, {1, NodeKind::kDeadEnd, {-a, 0}}, {2, NodeKind::kDeadEnd, {a, 0}}, {3, NodeKind::kDeadEnd, {0, b}}};
  w.spec.graph.edges = {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}};
  w.free_space.regions = {Polygon2{{{-a, -1}, {a, -1}, {a, 1}, {1, 1}, {1, b}, {-1, b}, {-1, 1}, {-a, 1}}, {}}};
  w.truth.walls = {MakeWall(0, {Seg({a, -1}, {-a, -1})}),
                   MakeWall(1, {Seg({-a, 1}, {-1, 1}), Seg({1, 1}, {a, 1})}),
                   MakeWall(2, {Seg({-a, -1}, {-a, 1})}),
                   MakeWall(3, {Seg({a, 1}, {a, -1})}),
                   MakeWall(4, {Seg({-1, 1}, {-1, b})}),
                   MakeWall(5, {Seg({1, b}, {1, 1})}),
                   MakeWall(6, {Seg({-1, b}, {1, b})})};
  return w;
}

// Exact ray casting of a Psm world: walls are the truth segments extruded
// from z = 0 to the ceiling; rgb is a flat colour per label.
class PsmRenderer : public Renderer {
 public:
  PsmRenderer(const Psm& psm, double ceiling) : psm_(psm), ceiling_(ceiling) {}
  RenderedImage Render(const PinholeIntrinsics& K, const Isometry3& T_world_camera) override {
    RenderedImage out;
    out.rgb = cv::Mat(K.height, K.width, CV_8UC3, cv::Scalar(0, 0, 0));
    out.depth = cv::Mat(K.height, K.width, CV_32FC1, cv::Scalar(0));
    out.labels = cv::Mat(K.height, K.width, CV_16UC1, cv::Scalar(0));
    const Eigen::Matrix3d R = T_world_camera.linear();
    const Vec3 c = T_world_camera.translation();
    for (int r = 0; r < K.height; ++r) {
      for (int col = 0; col < K.width; ++col) {
        const Vec3 ray_c = K.Ray(col + 0.5, r + 0.5);  // z = 1: the ray parameter is the z-depth
        const Vec3 d = R * ray_c;
        double best = std::numeric_limits<double>::infinity();
        std::uint16_t label = kLabelNothing;
        if (d.z() < -1e-12) best = -c.z() / d.z(), label = kLabelGround;
        if (d.z() > 1e-12 && (ceiling_ - c.z()) / d.z() < best) best = (ceiling_ - c.z()) / d.z(), label = kLabelCeiling;
        const Vec2 d2(d.x(), d.y());
        for (const Wall& w : psm_.walls)
          for (const WallSegment& s : w.segments) {
            const auto t = RaySegmentHit({c.x(), c.y()}, d2, s.segment());
            if (t && *t > 1e-9 && *t < best) {
              const double z = c.z() + *t * d.z();
              if (z >= 0 && z <= ceiling_) best = *t, label = WallLabel(w.id);
            }
          }
        if (label == kLabelNothing) continue;
        out.depth.at<float>(r, col) = static_cast<float>(best);
        out.labels.at<std::uint16_t>(r, col) = label;
        const int v = label == kLabelGround ? 60 : label == kLabelCeiling ? 200 : 100 + 10 * (label % 10);
        out.rgb.at<cv::Vec3b>(r, col) = cv::Vec3b(static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(255 - v), static_cast<std::uint8_t>((col * 7 + r) % 256));
      }
    }
    return out;
  }
  std::string_view name() const override { return "psm-test"; }

 private:
  Psm psm_;
  double ceiling_;
};

// A small camera (160 x 66, the default's 82 degrees).
inline PinholeIntrinsics SmallCamera() { return PinholeIntrinsics::FromHorizontalFov(160, 66, 82.0 * 3.14159265358979323846 / 180.0); }

// A sequence of at most `frames` frames along `route` at SmallCamera, no progress lines.
inline SequenceRequest SmallRequest(const std::string& route, int frames) {
  SequenceRequest r;
  r.route = route;
  r.rig.intrinsics = SmallCamera();
  r.trajectory.max_frames = frames;
  r.progress = false;
  return r;
}

// SmallRequest with every noise on: image noise, motion blur, noisy odometry.
inline SequenceRequest NoisyRequest(const std::string& route, int frames) {
  SequenceRequest r = SmallRequest(route, frames);
  r.noise.image_sigma = 4.0;
  r.noise.blur_samples = 3;
  r.noise.odometry_sigma_xy = 0.05;
  r.noise.odometry_sigma_theta = 0.02;
  return r;
}

// A fresh (removed) folder in the temp directory, named by test and process.
inline std::filesystem::path TempDir(const std::string& prefix, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / (prefix + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace hallway::simtest
