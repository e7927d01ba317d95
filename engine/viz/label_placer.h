#pragma once
// Placing text labels on a figure so that none overlaps another: each label
// tries its anchor first, then boxes shifted around it on rings of growing
// radius, and takes the first that lies inside the canvas and overlaps no
// label placed before it and no blocked area (the robot, a legend). A label
// with no free place is left out rather than drawn over another. Earlier
// labels win, so place the important ones first.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace hallway {

class LabelPlacer {
 public:
  explicit LabelPlacer(cv::Size canvas) : canvas_(canvas) {}
  // An area no label may cover.
  void Block(const cv::Rect& area) { blocked_.push_back(area); }
  // A free box of this size centred on the anchor or near it (up to
  // `max_shift` pixels away, 0: three times the box height); nullopt when
  // there is none. The box found is taken.
  std::optional<cv::Rect> Place(cv::Size box, cv::Point anchor, int max_shift = 0);
  const std::vector<cv::Rect>& placed() const { return placed_; }

 private:
  bool Free(const cv::Rect& r) const;
  cv::Size canvas_;
  std::vector<cv::Rect> placed_, blocked_;
};

// Draws `text` (Hershey simplex at `font_scale`) in a box placed by `placer`
// near `anchor`, on a white halo so that it reads over lines. Returns false
// when the label found no free place and was left out.
bool PutLabel(cv::Mat& image, LabelPlacer& placer, const std::string& text, cv::Point anchor, double font_scale, const cv::Scalar& colour,
              int max_shift = 0);

}  // namespace hallway
