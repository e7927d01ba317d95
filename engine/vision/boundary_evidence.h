#pragma once
// Evidence of the PSM's ground-wall boundaries in one frame (seed section 2:
// "a one-to-one correspondence between this representation and a set of
// ground-wall boundary lines in the ground-plane map").
//
// With the camera pose known, the horizon and the image of the world's
// vertical are known at every pixel:
//  - a segment whose direction is within vertical_tolerance of the image
//    vertical is a VERTICAL edge: evidence of a wall's end or a corner; its
//    lower end, when below the horizon, is back-projected to the map;
//  - any other segment lying wholly below the horizon (by horizon_margin_px)
//    is a candidate GROUND-WALL BOUNDARY: both ends are back-projected to the
//    ground plane, giving a map segment oriented so that the camera (free
//    space) is on its right, as wall segments are (engine/model/psm.h).
// Candidates beyond max_range are cut at it (depth from a row grows with the
// square of the distance, so far rows say little). Each end records whether
// it was seen inside the image (not cut by the image border, the lower edge
// or the range): only such an end can be where a wall really ends.
//
// Segments above the horizon (ceiling lines, tops of doors) are not part of
// the PSM and are left out; floor-tile grout and baseboard tops pass as
// candidates and are told apart later, by the hypotheses and their tracks,
// helped by MarkSurfaces (a line with the floor on both sides, the top of
// a band such as a baseboard).

#include <string>
#include <vector>

#include "engine/geometry/camera.h"
#include "engine/geometry/line2.h"
#include "engine/vision/line_segments.h"

namespace hallway {

struct BoundaryOptions {
  // A segment is vertical within this angle (rad) of the image vertical.
  double vertical_tolerance = 0.14;  // 8 degrees
  // Both ends must lie this far below the horizon (pixels at 965 wide).
  double horizon_margin_px = 3.0;
  // Largest map distance (m) from the camera of boundary evidence.
  double max_range = 10.0;
  // Shortest map segment (m) kept as a candidate.
  double min_map_length = 0.15;
  // An end within this many pixels (at 965 wide) of the image border is cut
  // by it. LSD stops a line that leaves the image well short of the border
  // (its gradients need neighbours, and the line's last pixels fall below
  // its density threshold), so a tight margin takes border cuts for ends
  // seen inside the image, which then make occluding ends and corners that
  // were never seen. Measured over the defaults and the development sweep
  // (6,472 frames), 8 / 20 / 40 / 80: PSM 21.2 / 23.7 / 24.8 / 23.9%, AOS
  // 65.3 / 72.9 / 76.5 / 73.1%.
  double border_margin_px = 40.0;
  // An end whose line meets the image's lower edge within border_margin_px
  // is carried on along its line to that edge: LSD stopped short of it, and
  // the foot was seen from the lower edge on (as the sim's observer sees it,
  // docs/sim.md). A side wall's near end otherwise starts about 0.5 m late
  // at 3 m and stays wrong until it leaves the scoring region. The sides
  // are not extended: a corner's end within the margin of a side border
  // would be carried past the corner (measured, docs/engine.md).
  bool extend_to_lower_edge = true;
  // A candidate whose two sides in the image look alike, with a contrast
  // (engine/vision/side_contrast.h) under alike_contrast over strips from
  // side_near_px to side_far_px off it (pixels at 965 wide), lies on one
  // surface (a floor joint): its sides_alike is set, and the filter weighs
  // a line mostly seen so as less likely a wall (filter.alike_log_prior).
  // 0 turns it off, and band_top with it (the band is told by the same
  // threshold). Measured on 2026-12-25 (docs/engine.md): thresholds
  // 0.5 / 1.0 / 2.0 gave PSM / AOS 47.8 / 90.6, 47.9 / 90.8, 47.8 / 90.7%
  // over the 9,141 frames at 482 (47.7 / 89.7% off).
  double side_near_px = 4.0;
  double side_far_px = 8.0;
  double alike_contrast = 1.0;
  // The tallest band (m, at the candidate's range) whose top band_top
  // marks, and the largest turn (rad) between its two edges in the image.
  // band_height 0 turns it off; 0.3 measured the same as 0.2, band_turn
  // 0.05 / 0.1 / 0.2 gave PSM / AOS 49.3 / 90.9, 49.7 / 90.9, 49.6 / 90.9%
  // over the 9,141 frames at 482, and 0.05 / 0.1 52.7 / 90.4, 53.0 / 90.3%
  // over the 8,111 at 965 (2026-12-25, docs/engine.md).
  double band_height = 0.2;
  double band_turn = 0.1;
  bool IsValid(std::string* why) const;
};

struct BoundaryCandidate {
  Segment2 map;                          // on the ground plane, free space on its right
  bool end_inside[2] = {false, false};   // end a / b seen inside the image
  ImageSegment image;                    // the image segment (a, b as on the map)
  double range = 0.0;                    // map distance of the nearest point from the camera
  // How far (m) its farther end moves on the map per pixel of image error:
  // range^2 / (fy * camera height), the depth resolution of a row there.
  double metres_per_pixel = 0.0;
  bool sides_alike = false;  // set by MarkSurfaces
  bool band_top = false;     // set by MarkSurfaces
};

struct VerticalEdge {
  ImageSegment image;
  bool has_foot = false;        // the lower end is below the horizon
  Vec2 foot = Vec2::Zero();     // its ground point (when has_foot)
};

struct FrameBoundaries {
  Vec2 camera = Vec2::Zero();  // the camera's ground position
  std::vector<BoundaryCandidate> candidates;
  std::vector<VerticalEdge> verticals;
};

FrameBoundaries ExtractBoundaries(const std::vector<ImageSegment>& segments, const PinholeIntrinsics& K, const Isometry3& T_world_camera,
                                  const BoundaryOptions& options = {});

// Sets, from how `gray` (the CV_8UC1 frame the segments were found in, of
// K's size) looks beside each candidate: sides_alike, both sides alike (a
// line on one surface); band_top, the top of a band standing on another
// candidate below it in the image (the top edge of a baseboard, whose foot
// is the other): the band between them looks the same from both, and what
// lies below the lower one looks different.
void MarkSurfaces(const cv::Mat& gray, const PinholeIntrinsics& K, const BoundaryOptions& options, FrameBoundaries& boundaries);

}  // namespace hallway
