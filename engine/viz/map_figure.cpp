#include "engine/viz/map_figure.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "engine/viz/label_placer.h"

namespace hallway {

bool MapFigureOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(pixels_per_metre > 0 && std::isfinite(pixels_per_metre))) return fail("pixels_per_metre: must be > 0");
  if (max_size < 64 || max_size > 16384) return fail("max_size: must be in [64, 16384]");
  // Beyond 100 km the figure's scale underflows to one pixel.
  if (!(view_radius >= 0 && view_radius <= 1e5)) return fail("view_radius: must be in [0, 100000] m");
  if (!(margin >= 0 && std::isfinite(margin))) return fail("margin: must be >= 0");
  if (!(arrow_length > 0 && std::isfinite(arrow_length))) return fail("arrow_length: must be > 0");
  if (!(field_radius >= 0 && field_radius <= 1e5)) return fail("field_radius: must be in [0, 100000] m");
  if (!(font_scale >= 0.2 && font_scale <= 4.0)) return fail("font_scale: must be in [0.2, 4]");
  return true;
}

namespace {

// BGR colours.
const cv::Scalar kWhite(255, 255, 255), kWall(40, 40, 40), kGreen(40, 170, 40), kYellow(0, 200, 240), kRed(40, 40, 220),
    kBlue(200, 90, 20), kPink(180, 105, 255), kGrey(200, 200, 200), kText(30, 30, 30), kUnderlay(205, 205, 205);

// Map (x, y) -> pixel, y up.
struct View {
  double x0, y1, s;
  cv::Point2d operator()(const Vec2& p) const { return {(p.x() - x0) * s, (y1 - p.y()) * s}; }
  cv::Point P(const Vec2& p) const {
    const cv::Point2d q = (*this)(p);
    return {static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y))};
  }
};

// The arrow's shaft from -> base and its head, in pixels.
void DrawArrowShape(cv::Mat& img, cv::Point from, cv::Point base, const std::vector<cv::Point>& head, const cv::Scalar& colour, bool filled,
                    int thickness = 3) {
  cv::line(img, from, base, colour, thickness, cv::LINE_AA);
  if (filled) cv::fillConvexPoly(img, head, colour, cv::LINE_AA);
  else {
    cv::fillConvexPoly(img, head, kWhite, cv::LINE_AA);
    cv::polylines(img, head, true, colour, 2, cv::LINE_AA);
  }
}

void Arrow(cv::Mat& img, const View& v, const Vec2& from, double psi, double length, const cv::Scalar& colour, bool filled) {
  const Vec2 u = UnitVector(psi);
  const Vec2 tip = from + length * u;
  const double head = std::min(0.35, 0.3 * length);
  const Vec2 base = tip - head * u;
  const Vec2 side = 0.5 * head * Perp(u);
  DrawArrowShape(img, v.P(from), v.P(base), {v.P(tip), v.P(base + side), v.P(base - side)}, colour, filled);
}

cv::Scalar ArrowColour(OpportunityType t) {
  switch (t) {
    case OpportunityType::kPotential: return kYellow;
    case OpportunityType::kUnnavigable: return kRed;
    default: return kGreen;
  }
}

// Full knowledge: observed, unnavigable, exiting (what lies beyond the field
// is not part of the star); incomplete: partially observed, potential,
// beginning.
bool FullKnowledge(OpportunityType t) {
  return t == OpportunityType::kObserved || t == OpportunityType::kUnnavigable || t == OpportunityType::kExiting;
}

void DrawEndpoint(cv::Mat& img, cv::Point p, int radius, EndpointType type) {
  switch (type) {
    case EndpointType::kDihedral: cv::circle(img, p, radius, kGreen, cv::FILLED, cv::LINE_AA); break;
    case EndpointType::kOccluding: cv::circle(img, p, radius, kYellow, cv::FILLED, cv::LINE_AA); break;
    case EndpointType::kIndefinite:
      cv::circle(img, p, radius, kWhite, cv::FILLED, cv::LINE_AA);
      cv::circle(img, p, radius, kRed, 2, cv::LINE_AA);
      break;
  }
}

cv::Size TextSize(const std::string& text, double font_scale) {
  int baseline = 0;
  const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font_scale, 1, &baseline);
  return {ts.width, ts.height + baseline};
}

// Each wall's id beside each of its segments (the part inside the
// image), on its free side.
void DrawWallIndices(cv::Mat& img, const View& v, const Psm& psm, double font_scale, LabelPlacer& placer) {
  const cv::Rect frame(0, 0, img.cols, img.rows);
  const int offset = TextSize("0", font_scale).height;
  for (std::size_t k = 0; k < psm.walls.size(); ++k)
    for (const WallSegment& seg : psm.walls[k].segments) {
      cv::Point a = v.P(seg.first.p), b = v.P(seg.second.p);
      if (!cv::clipLine(frame, a, b)) continue;
      const Vec2 along(b.x - a.x, b.y - a.y);
      if (along.norm() < 1.0) continue;
      // Free space is on the right of first -> second on the map; the image's y is down, so it is on the left here.
      const Vec2 free_side = Vec2(along.y(), -along.x()).normalized() * offset;
      const cv::Point anchor((a.x + b.x) / 2 + static_cast<int>(std::lround(free_side.x())), (a.y + b.y) / 2 + static_cast<int>(std::lround(free_side.y())));
      PutLabel(img, placer, std::to_string(psm.walls[k].id), anchor, font_scale, WallColour(static_cast<int>(k)));
    }
}

}  // namespace

cv::Scalar WallColour(int k) {
  // Dark enough to read as text on white, apart from the endpoints' green,
  // yellow and red and the robot's blue.
  static const cv::Scalar kPalette[] = {{170, 50, 130}, {0, 120, 235}, {140, 130, 0}, {160, 40, 200}, {30, 80, 130},
                                        {0, 128, 128}, {120, 90, 60},  {90, 0, 160},  {0, 60, 120}, {60, 60, 60}};
  constexpr int n = sizeof kPalette / sizeof kPalette[0];
  return kPalette[((k % n) + n) % n];
}

cv::Scalar UnderlayColour() { return kUnderlay; }

cv::Mat DrawMapFigure(const Psm& psm, const Aos* aos, const Pose2* robot, const MapFigureOptions& o, const Psm* underlay) {
  std::string why;
  if (!o.IsValid(&why)) ThrowInputError("map figure options", why);
  // Bounds.
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  auto grow = [&](const Vec2& p) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  };
  if (o.view_radius > 0 && robot) {
    grow(robot->position() - Vec2(o.view_radius, o.view_radius));
    grow(robot->position() + Vec2(o.view_radius, o.view_radius));
  } else {
    for (const Wall& w : psm.walls)
      for (const WallSegment& s : w.segments) {
        grow(s.first.p);
        grow(s.second.p);
      }
    if (robot) {
      grow(robot->position() - Vec2(o.arrow_length, o.arrow_length));
      grow(robot->position() + Vec2(o.arrow_length, o.arrow_length));
    }
    if (aos)
      for (const Opportunity& op : aos->opportunities) {
        grow(op.gateway.p1);
        if (op.gateway.p2) grow(*op.gateway.p2);
      }
    if (!std::isfinite(x0)) grow(Vec2::Zero());
    x0 -= o.margin, y0 -= o.margin, x1 += o.margin, y1 += o.margin;
  }
  x1 = std::max(x1, x0 + 1.0);
  y1 = std::max(y1, y0 + 1.0);
  double s = o.pixels_per_metre;
  s = std::min(s, o.max_size / std::max(x1 - x0, y1 - y0));
  const View v{x0, y1, s};
  const int W = std::max(1, static_cast<int>(std::ceil((x1 - x0) * s)));
  const int H = std::max(1, static_cast<int>(std::ceil((y1 - y0) * s)));
  cv::Mat img(H, W, CV_8UC3, kWhite);

  if (robot && o.field_radius > 0)
    cv::circle(img, v.P(robot->position()), static_cast<int>(std::lround(o.field_radius * s)), kGrey, 1, cv::LINE_AA);

  // The underlay (the truth) beneath, wider than the walls so that it shows beside them.
  if (underlay)
    for (const Wall& w : underlay->walls)
      for (const WallSegment& seg : w.segments) cv::line(img, v.P(seg.first.p), v.P(seg.second.p), kUnderlay, 7, cv::LINE_AA);

  // Walls, then endpoints on top.
  for (std::size_t k = 0; k < psm.walls.size(); ++k)
    for (const WallSegment& seg : psm.walls[k].segments)
      cv::line(img, v.P(seg.first.p), v.P(seg.second.p), o.wall_colours ? WallColour(static_cast<int>(k)) : kWall, 3, cv::LINE_AA);
  const int er = std::max(3, static_cast<int>(std::lround(0.1 * s)));
  for (const Wall& w : psm.walls)
    for (const WallSegment& seg : w.segments)
      for (const Endpoint* e : {&seg.first, &seg.second}) DrawEndpoint(img, v.P(e->p), er, e->type);

  // Labels: the summary line, the scale bar and the robot are kept free; the star's labels are placed before the walls' indices.
  LabelPlacer placer(img.size());
  const double bar = s >= 30 ? 1.0 : 5.0;
  const std::string summary =
      aos ? std::string(aos->AtPlace() ? "at a place" : "on a path") + ", " + std::to_string(aos->paths) + " path(s)" : std::string();
  const double bar_font = 0.9 * o.font_scale;
  if (o.draw_summary) {
    if (aos) placer.Block(cv::Rect(cv::Point(10, 20 - TextSize(summary, o.font_scale).height), TextSize(summary, o.font_scale)) + cv::Size(2, 6));
    placer.Block(cv::Rect(0, H - 20, 16 + static_cast<int>(std::lround(bar * s)) + TextSize("5 m", bar_font).width, 20));
  }
  const int rr = std::max(4, static_cast<int>(std::lround(0.15 * s)));
  if (robot) {
    const cv::Point c = v.P(robot->position());
    placer.Block(cv::Rect(c.x - rr - 2, c.y - rr - 2, 2 * rr + 4, 2 * rr + 4));
  }

  if (aos && o.draw_gateways)
    for (const Opportunity& op : aos->opportunities) {
      if (op.type == OpportunityType::kUnnavigable) continue;
      const Vec2 a = op.gateway.p1;
      const Vec2 b = op.gateway.p2 ? *op.gateway.p2 : Vec2(a + 0.6 * Perp(UnitVector(op.gateway.psi)));
      cv::line(img, v.P(a), v.P(b), kPink, 2, op.gateway.p2 ? cv::LINE_AA : cv::LINE_4);
    }

  if (robot) {
    const Vec2 r = robot->position();
    if (aos && o.draw_star) {
      for (const Opportunity& op : aos->opportunities) Arrow(img, v, r, op.gateway.psi, o.arrow_length, ArrowColour(op.type), FullKnowledge(op.type));
      for (const Opportunity& op : aos->opportunities) {
        const Vec2 label = r + (o.arrow_length + 0.35) * UnitVector(op.gateway.psi);
        const std::string text = std::to_string(op.path) + ToString(op.direction);
        const cv::Point c = v.P(label);
        if (o.avoid_overlaps) {
          PutLabel(img, placer, text, c, o.font_scale, kText);
          continue;
        }
        int baseline = 0;
        const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, o.font_scale, 1, &baseline);
        cv::putText(img, text, {c.x - ts.width / 2, c.y + ts.height / 2}, cv::FONT_HERSHEY_SIMPLEX, o.font_scale, kText, 1, cv::LINE_AA);
      }
    }
    cv::circle(img, v.P(r), rr, kBlue, cv::FILLED, cv::LINE_AA);
    cv::line(img, v.P(r), v.P(r + 0.4 * robot->heading()), kBlue, 2, cv::LINE_AA);
  }
  if (o.wall_colours) DrawWallIndices(img, v, psm, o.font_scale, placer);

  if (o.draw_summary) {
    // Scale bar: 1 m (or 5 m when 1 m is under 30 pixels).
    const cv::Point b0(10, H - 12), b1(10 + static_cast<int>(std::lround(bar * s)), H - 12);
    cv::line(img, b0, b1, kText, 2);
    cv::line(img, b0 + cv::Point(0, -4), b0 + cv::Point(0, 4), kText, 2);
    cv::line(img, b1 + cv::Point(0, -4), b1 + cv::Point(0, 4), kText, 2);
    cv::putText(img, bar == 1.0 ? "1 m" : "5 m", {b1.x + 6, H - 7}, cv::FONT_HERSHEY_SIMPLEX, bar_font, kText, 1, cv::LINE_AA);
    if (aos) cv::putText(img, summary, {10, 20}, cv::FONT_HERSHEY_SIMPLEX, o.font_scale, kText, 1, cv::LINE_AA);
  }
  return img;
}

cv::Mat DrawMapLegend(int width, double font_scale) {
  HALLWAY_CHECK(width > 0 && font_scale > 0);
  const int th = TextSize("Ag", font_scale).height;
  const int sw = 3 * th;  // swatch width
  const int row = th + 6, gap = th;
  // One item: a swatch drawn into a th x sw box at (x, y) and its text.
  struct Item {
    std::string text;
    std::function<void(cv::Mat&, cv::Rect)> swatch;
  };
  auto line = [](cv::Scalar c, int t) { return [c, t](cv::Mat& m, cv::Rect r) { cv::line(m, {r.x, r.y + r.height / 2}, {r.x + r.width, r.y + r.height / 2}, c, t, cv::LINE_AA); }; };
  auto dot = [](EndpointType type) {
    return [type](cv::Mat& m, cv::Rect r) { DrawEndpoint(m, {r.x + r.width / 2, r.y + r.height / 2}, std::max(3, r.height / 3), type); };
  };
  auto arrow = [](cv::Scalar c, bool filled) {
    return [c, filled](cv::Mat& m, cv::Rect r) {
      const int y = r.y + r.height / 2, head = std::max(4, r.height / 2);
      const cv::Point from(r.x, y), tip(r.x + r.width, y), base(tip.x - head, y);
      DrawArrowShape(m, from, base, {tip, {base.x, y - head / 2 - 1}, {base.x, y + head / 2 + 1}}, c, filled, 2);
    };
  };
  const std::vector<Item> items = {
      {"wall (its index)",
       [](cv::Mat& m, cv::Rect r) {
         for (int k = 0; k < 3; ++k)
           cv::line(m, {r.x + k * r.width / 3, r.y + r.height / 2}, {r.x + (k + 1) * r.width / 3 - 2, r.y + r.height / 2}, WallColour(k), 3);
       }},
      {"truth", line(kUnderlay, 7)},
      {"dihedral", dot(EndpointType::kDihedral)},
      {"occluding", dot(EndpointType::kOccluding)},
      {"indefinite", dot(EndpointType::kIndefinite)},
      {"robot",
       [](cv::Mat& m, cv::Rect r) { cv::circle(m, {r.x + r.width / 2, r.y + r.height / 2}, std::max(3, r.height / 3), kBlue, cv::FILLED, cv::LINE_AA); }},
      {"navigable, known", arrow(kGreen, true)},
      {"navigable, incomplete", arrow(kGreen, false)},
      {"potential", arrow(kYellow, false)},
      {"unnavigable", arrow(kRed, true)},
      {"1+ path 1, + direction", [](cv::Mat&, cv::Rect) {}},
  };
  // Flow the items into lines, then draw.
  std::vector<cv::Point> at;
  int x = 4, y = 3;
  for (const Item& it : items) {
    const int w = sw + 4 + TextSize(it.text, font_scale).width;
    if (x > 4 && x + w > width - 4) x = 4, y += row;
    at.emplace_back(x, y);
    x += w + gap;
  }
  cv::Mat img(y + row + 3, width, CV_8UC3, kWhite);
  for (std::size_t i = 0; i < items.size(); ++i) {
    items[i].swatch(img, cv::Rect(at[i].x, at[i].y + 1, sw, th));
    cv::putText(img, items[i].text, {at[i].x + sw + 4, at[i].y + th}, cv::FONT_HERSHEY_SIMPLEX, font_scale, kText, 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace hallway
