#pragma once
// One row of three pictures per frame, as in the seed's figures 5 to 8:
//   1. the frame's image with the MAP PSM's ground-wall boundaries drawn
//      where they project, each wall in its own colour with its index, and
//      the truth's boundaries as thin lines (when there is a truth);
//   2. the PSM on the ground-plane map: walls by index, endpoints by type,
//      the robot in blue, the truth in light grey beneath;
//   3. the AOS at the robot: an arrow per opportunity by type, with its
//      "path/direction" label;
// and under the row the caller's notes (verdicts and reasons, the posterior)
// and the legend. Every panel is drawn at its final size, so text stays
// sharp when the row is small; no label overlaps another.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/geometry/camera.h"
#include "engine/geometry/pose2.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway::viz {

struct FrameRowInput {
  cv::Mat image;  // the frame's picture, BGR 8-bit
  PinholeIntrinsics K;
  Isometry3 T_world_camera = Isometry3::Identity();
  Pose2 robot;
  Psm psm;  // the MAP estimate
  Aos aos;  // the AOS of the estimate at the robot
  std::optional<Psm> truth;        // the frame's knowledge Psm, when the sequence has truth
  std::vector<std::string> notes;  // lines under the row (cut to its width)
};

struct FrameRowOptions {
  // Height (pixels) of the panels: the image is scaled to it and the two
  // map panels are squares of it. 0: the image's own height.
  int height = 0;
  // Half-width (m) of the PSM panel and of the AOS panel around the robot.
  double map_radius = 6.0;
  double star_radius = 3.0;
  bool legend = true;
  bool IsValid(std::string* why) const;
};

// Where the parts of a drawn row are.
struct FrameRowLayout {
  cv::Rect image_panel, psm_panel, aos_panel, notes, legend;
  std::vector<cv::Rect> image_labels;  // the wall indices placed in panel 1
};

// The row, BGR 8-bit, of even width and height (video encoders want them).
// Throws InputError on invalid options or an empty image.
cv::Mat DrawFrameRow(const FrameRowInput& input, const FrameRowOptions& options = {}, FrameRowLayout* layout = nullptr);

// The font scale the row uses for panels `height` pixels high.
double RowFontScale(int height);

}  // namespace hallway::viz
