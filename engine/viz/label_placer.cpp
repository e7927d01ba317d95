#include "engine/viz/label_placer.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace hallway {

bool LabelPlacer::Free(const cv::Rect& r) const {
  if (r.x < 0 || r.y < 0 || r.x + r.width > canvas_.width || r.y + r.height > canvas_.height) return false;
  for (const std::vector<cv::Rect>* list : {&placed_, &blocked_})
    for (const cv::Rect& o : *list)
      if ((r & o).area() > 0) return false;
  return true;
}

std::optional<cv::Rect> LabelPlacer::Place(cv::Size box, cv::Point anchor, int max_shift) {
  if (max_shift <= 0) max_shift = 3 * std::max(1, box.height);
  const cv::Point corner(anchor.x - box.width / 2, anchor.y - box.height / 2);
  const cv::Rect centred(corner, box);
  if (Free(centred)) return placed_.push_back(centred), centred;
  // Rings of 12 directions, a step of half the box height apart.
  const int step = std::max(2, box.height / 2);
  for (int radius = step; radius <= max_shift; radius += step)
    for (int k = 0; k < 12; ++k) {
      const double a = k * 3.14159265358979323846 / 6.0;
      const cv::Point shift(static_cast<int>(std::lround(radius * std::cos(a) * (0.5 + 0.5 * box.width / std::max(1, box.height)))),
                            static_cast<int>(std::lround(-radius * std::sin(a))));
      const cv::Rect r(corner + shift, box);
      if (Free(r)) return placed_.push_back(r), r;
    }
  return std::nullopt;
}

bool PutLabel(cv::Mat& image, LabelPlacer& placer, const std::string& text, cv::Point anchor, double font_scale, const cv::Scalar& colour,
              int max_shift) {
  int baseline = 0;
  const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font_scale, 1, &baseline);
  const cv::Size box(ts.width + 2, ts.height + baseline + 2);
  const std::optional<cv::Rect> r = placer.Place(box, anchor, max_shift);
  if (!r) return false;
  cv::rectangle(image, *r, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::putText(image, text, {r->x + 1, r->y + 1 + ts.height}, cv::FONT_HERSHEY_SIMPLEX, font_scale, colour, 1, cv::LINE_AA);
  return true;
}

}  // namespace hallway
