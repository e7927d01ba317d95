#include "engine/viz/map_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"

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
  return true;
}

namespace {

// BGR colours.
const cv::Scalar kWhite(255, 255, 255), kWall(40, 40, 40), kGreen(40, 170, 40), kYellow(0, 200, 240), kRed(40, 40, 220),
    kBlue(200, 90, 20), kPink(180, 105, 255), kGrey(200, 200, 200), kText(30, 30, 30);

// Map (x, y) -> pixel, y up.
struct View {
  double x0, y1, s;
  cv::Point2d operator()(const Vec2& p) const { return {(p.x() - x0) * s, (y1 - p.y()) * s}; }
  cv::Point P(const Vec2& p) const {
    const cv::Point2d q = (*this)(p);
    return {static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y))};
  }
};

void Arrow(cv::Mat& img, const View& v, const Vec2& from, double psi, double length, const cv::Scalar& colour, bool filled) {
  const Vec2 u = UnitVector(psi);
  const Vec2 tip = from + length * u;
  const double head = std::min(0.35, 0.3 * length);
  const Vec2 base = tip - head * u;
  const Vec2 side = 0.5 * head * Perp(u);
  cv::line(img, v.P(from), v.P(base), colour, 3, cv::LINE_AA);
  std::vector<cv::Point> tri = {v.P(tip), v.P(base + side), v.P(base - side)};
  if (filled) cv::fillConvexPoly(img, tri, colour, cv::LINE_AA);
  else {
    cv::fillConvexPoly(img, tri, kWhite, cv::LINE_AA);
    cv::polylines(img, tri, true, colour, 2, cv::LINE_AA);
  }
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

}  // namespace

cv::Mat DrawMapFigure(const Psm& psm, const Aos* aos, const Pose2* robot, const MapFigureOptions& o) {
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

  // Walls, then endpoints on top.
  for (const Wall& w : psm.walls)
    for (const WallSegment& seg : w.segments) cv::line(img, v.P(seg.first.p), v.P(seg.second.p), kWall, 3, cv::LINE_AA);
  const int er = std::max(3, static_cast<int>(std::lround(0.1 * s)));
  for (const Wall& w : psm.walls)
    for (const WallSegment& seg : w.segments)
      for (const Endpoint* e : {&seg.first, &seg.second}) {
        switch (e->type) {
          case EndpointType::kDihedral: cv::circle(img, v.P(e->p), er, kGreen, cv::FILLED, cv::LINE_AA); break;
          case EndpointType::kOccluding: cv::circle(img, v.P(e->p), er, kYellow, cv::FILLED, cv::LINE_AA); break;
          case EndpointType::kIndefinite:
            cv::circle(img, v.P(e->p), er, kWhite, cv::FILLED, cv::LINE_AA);
            cv::circle(img, v.P(e->p), er, kRed, 2, cv::LINE_AA);
            break;
        }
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
    if (aos) {
      for (const Opportunity& op : aos->opportunities) {
        Arrow(img, v, r, op.gateway.psi, o.arrow_length, ArrowColour(op.type), FullKnowledge(op.type));
        const Vec2 label = r + (o.arrow_length + 0.35) * UnitVector(op.gateway.psi);
        const std::string text = std::to_string(op.path) + ToString(op.direction);
        int baseline = 0;
        const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
        const cv::Point c = v.P(label);
        cv::putText(img, text, {c.x - ts.width / 2, c.y + ts.height / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kText, 1, cv::LINE_AA);
      }
    }
    const int rr = std::max(4, static_cast<int>(std::lround(0.15 * s)));
    cv::circle(img, v.P(r), rr, kBlue, cv::FILLED, cv::LINE_AA);
    cv::line(img, v.P(r), v.P(r + 0.4 * robot->heading()), kBlue, 2, cv::LINE_AA);
  }

  // Scale bar: 1 m (or 5 m when 1 m is under 30 pixels).
  const double bar = s >= 30 ? 1.0 : 5.0;
  const cv::Point b0(10, H - 12), b1(10 + static_cast<int>(std::lround(bar * s)), H - 12);
  cv::line(img, b0, b1, kText, 2);
  cv::line(img, b0 + cv::Point(0, -4), b0 + cv::Point(0, 4), kText, 2);
  cv::line(img, b1 + cv::Point(0, -4), b1 + cv::Point(0, 4), kText, 2);
  cv::putText(img, bar == 1.0 ? "1 m" : "5 m", {b1.x + 6, H - 7}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kText, 1, cv::LINE_AA);
  if (aos) {
    const std::string summary = std::string(aos->AtPlace() ? "at a place" : "on a path") + ", " + std::to_string(aos->paths) + " path(s)";
    cv::putText(img, summary, {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kText, 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace hallway
