#include "tools/viz/frame_row.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "engine/geometry/back_projection.h"
#include "engine/viz/label_placer.h"
#include "engine/viz/map_figure.h"

namespace hallway::viz {

bool FrameRowOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (height != 0 && (height < 64 || height > 4096)) return fail("height: must be 0 or in [64, 4096]");
  if (!(map_radius > 0.5 && map_radius < 1000)) return fail("map_radius: must be in (0.5, 1000)");
  if (!(star_radius > 0.5 && star_radius < 1000)) return fail("star_radius: must be in (0.5, 1000)");
  return true;
}

double RowFontScale(int height) { return std::clamp(0.55 * height / 400.0, 0.3, 0.8); }

namespace {

// The parts of each segment of `psm` that project into the image, in panel
// pixels (`scale` from image to panel), as polylines with their wall's id.
struct Projected {
  int wall;     // place in psm.walls
  int wall_id;
  std::vector<cv::Point> points;
};
std::vector<Projected> ProjectBoundaries(const Psm& psm, const PinholeIntrinsics& K, const Isometry3& T_world_camera, double scale) {
  const Isometry3 T_camera_world = T_world_camera.inverse();
  std::vector<Projected> out;
  for (std::size_t k = 0; k < psm.walls.size(); ++k)
    for (const WallSegment& s : psm.walls[k].segments) {
      const int id = psm.walls[k].id, wall = static_cast<int>(k);
      constexpr int kSteps = 64;
      std::vector<cv::Point> pts;
      for (int step = 0; step <= kSteps; ++step) {
        const Vec2 p = s.first.p + (s.second.p - s.first.p) * (static_cast<double>(step) / kSteps);
        if (auto uv = ProjectWorld(K, T_camera_world, Vec3(p.x(), p.y(), 0.0))) {
          pts.emplace_back(static_cast<int>(std::lround(uv->x() * scale)), static_cast<int>(std::lround(uv->y() * scale)));
        } else if (!pts.empty()) {
          if (pts.size() > 1) out.push_back({wall, id, pts});
          pts.clear();
        }
      }
      if (pts.size() > 1) out.push_back({wall, id, pts});
    }
  return out;
}

cv::Mat ImagePanel(const FrameRowInput& in, int height, double font_scale, std::vector<cv::Rect>* labels) {
  const double scale = static_cast<double>(height) / in.image.rows;
  cv::Mat panel;
  cv::resize(in.image, panel, cv::Size(std::max(1, static_cast<int>(std::lround(in.image.cols * scale))), height), 0, 0,
             scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const double to_panel = static_cast<double>(panel.cols) / in.K.width;
  const int thickness = std::max(2, height / 130);
  const std::vector<Projected> estimate = ProjectBoundaries(in.psm, in.K, in.T_world_camera, to_panel);
  for (const Projected& p : estimate) cv::polylines(panel, p.points, false, WallColour(p.wall), thickness, cv::LINE_AA);
  // The truth on top, thin: where the estimate is right it runs inside the estimate's line.
  if (in.truth)
    for (const Projected& p : ProjectBoundaries(*in.truth, in.K, in.T_world_camera, to_panel))
      cv::polylines(panel, p.points, false, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  LabelPlacer placer(panel.size());
  for (const Projected& p : estimate) {
    // Above the boundary's visible middle (on the wall).
    const cv::Point mid = p.points[p.points.size() / 2];
    const cv::Rect inside(0, 0, panel.cols, panel.rows);
    if (!inside.contains(mid)) continue;
    PutLabel(panel, placer, std::to_string(p.wall_id), mid + cv::Point(0, -static_cast<int>(18 * font_scale)), font_scale, WallColour(p.wall));
  }
  if (labels) *labels = placer.placed();
  return panel;
}

// A map figure of exactly size x size pixels (cropped or padded white).
cv::Mat Square(const cv::Mat& m, int size) {
  cv::Mat out(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect r(0, 0, std::min(size, m.cols), std::min(size, m.rows));
  m(r).copyTo(out(r));
  return out;
}

std::string CutToWidth(std::string text, int width, double font_scale) {
  int baseline = 0;
  auto w = [&](const std::string& t) { return cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, font_scale, 1, &baseline).width; };
  if (w(text) <= width) return text;
  while (!text.empty() && w(text + "...") > width) text.pop_back();
  return text + "...";
}

}  // namespace

cv::Mat DrawFrameRow(const FrameRowInput& in, const FrameRowOptions& o, FrameRowLayout* layout) {
  std::string why;
  if (!o.IsValid(&why)) ThrowInputError("frame row options", why);
  if (in.image.empty() || in.image.type() != CV_8UC3) ThrowInputError("frame row", "the image is empty or not 8-bit BGR");
  const int h = o.height > 0 ? o.height : in.image.rows;
  const double font = RowFontScale(h);
  FrameRowLayout lay;
  const cv::Mat image = ImagePanel(in, h, font, &lay.image_labels);

  MapFigureOptions map;
  map.view_radius = o.map_radius;
  map.pixels_per_metre = h / (2.0 * o.map_radius);
  map.max_size = std::max(64, h);
  map.draw_star = false;
  map.draw_gateways = false;
  map.wall_colours = true;
  map.font_scale = font;
  map.avoid_overlaps = true;
  const cv::Mat psm_panel = Square(DrawMapFigure(in.psm, nullptr, &in.robot, map, in.truth ? &*in.truth : nullptr), h);

  MapFigureOptions star = map;
  star.view_radius = o.star_radius;
  star.pixels_per_metre = h / (2.0 * o.star_radius);
  star.draw_star = true;
  star.draw_gateways = true;
  star.wall_colours = false;
  star.arrow_length = 0.5 * o.star_radius;
  const cv::Mat aos_panel = Square(DrawMapFigure(in.psm, &in.aos, &in.robot, star), h);

  const int width = image.cols + 2 * h + 2;  // a 1-pixel grey rule between panels
  const int line_height = static_cast<int>(std::lround(32 * font)) + 2;
  const cv::Mat legend = o.legend ? DrawMapLegend(width, font) : cv::Mat();
  const int notes_height = static_cast<int>(in.notes.size()) * line_height + (in.notes.empty() ? 0 : 6);
  int total = h + notes_height + legend.rows;
  cv::Mat row(total + (total % 2), width + (width % 2), CV_8UC3, cv::Scalar(255, 255, 255));
  lay.image_panel = cv::Rect(0, 0, image.cols, h);
  lay.psm_panel = cv::Rect(image.cols + 1, 0, h, h);
  lay.aos_panel = cv::Rect(image.cols + h + 2, 0, h, h);
  image.copyTo(row(lay.image_panel));
  psm_panel.copyTo(row(lay.psm_panel));
  aos_panel.copyTo(row(lay.aos_panel));
  cv::line(row, {image.cols, 0}, {image.cols, h - 1}, cv::Scalar(160, 160, 160));
  cv::line(row, {image.cols + h + 1, 0}, {image.cols + h + 1, h - 1}, cv::Scalar(160, 160, 160));
  cv::line(row, {0, h}, {width - 1, h}, cv::Scalar(160, 160, 160));
  lay.notes = cv::Rect(0, h + 1, width, notes_height);
  for (std::size_t i = 0; i < in.notes.size(); ++i)
    cv::putText(row, CutToWidth(in.notes[i], width - 8, font), {4, h + 3 + static_cast<int>(i + 1) * line_height - line_height / 4},
                cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  if (!legend.empty()) {
    lay.legend = cv::Rect(0, h + notes_height, width, legend.rows);
    legend.copyTo(row(lay.legend));
  }
  if (layout) *layout = lay;
  return row;
}

}  // namespace hallway::viz
