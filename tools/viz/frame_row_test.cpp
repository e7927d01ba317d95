// The row of three on a hand-made corridor: the panels have the sizes the
// header promises, and each shows its colours where the walls, endpoints,
// robot and arrows project, at the seed's height (400), the main job's (200)
// and the smallest asked for (133).
#include "tools/viz/frame_row.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/geometry/back_projection.h"
#include "engine/viz/map_figure.h"

namespace hallway::viz {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A straight corridor 2 m wide along +x around the robot at the origin; the
// truth is 0.3 m wider on each side.
Psm Corridor(double half_width) {
  Psm psm;
  psm.walls.push_back(MakeWall(0, {{{{-3, half_width}, EndpointType::kDihedral}, {{8, half_width}, EndpointType::kIndefinite}}}));
  psm.walls.push_back(MakeWall(1, {{{{8, -half_width}, EndpointType::kOccluding}, {{-3, -half_width}, EndpointType::kDihedral}}}));
  return psm;
}

FrameRowInput Input(int width, int height) {
  FrameRowInput in;
  in.K = PinholeIntrinsics::FromHorizontalFov(width, height, 82.0 * kPi / 180.0);
  in.image = cv::Mat(height, width, CV_8UC3, cv::Scalar(128, 128, 128));
  in.robot = Pose2{0, 0, 0};
  in.T_world_camera = CameraPoseOnRobot(in.robot, CameraMount{});
  in.psm = Corridor(1.0);
  in.truth = Corridor(1.3);
  Opportunity ahead, behind;
  ahead.type = OpportunityType::kObserved;
  ahead.gateway = {{2, 1}, Vec2(2, -1), 0.0};
  behind.type = OpportunityType::kUnnavigable;
  behind.direction = PathDirection::kMinus;
  behind.gateway = {{-2, -1}, Vec2(-2, 1), kPi};
  in.aos.opportunities = {ahead, behind};
  in.aos.paths = 1;
  in.notes = {"frame 7 (0.7 s): PSM wrong: wall 3 unmatched", "AOS correct", "posterior: 4 hypotheses, MAP p = 0.81"};
  return in;
}

// True when some pixel within `radius` of p has a colour within `tolerance` (per channel) of c.
bool ColourNear(const cv::Mat& m, cv::Point p, const cv::Scalar& c, int radius = 2, int tolerance = 40) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const cv::Point q = p + cv::Point(dx, dy);
      if (q.x < 0 || q.y < 0 || q.x >= m.cols || q.y >= m.rows) continue;
      const cv::Vec3b v = m.at<cv::Vec3b>(q);
      if (std::abs(v[0] - c[0]) <= tolerance && std::abs(v[1] - c[1]) <= tolerance && std::abs(v[2] - c[2]) <= tolerance) return true;
    }
  return false;
}

bool AnyColour(const cv::Mat& m, const cv::Scalar& c, int tolerance = 30) {
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      if (ColourNear(m, {x, y}, c, 0, tolerance)) return true;
  return false;
}

cv::Point ImagePoint(const FrameRowInput& in, double scale, Vec2 p) {
  const auto uv = ProjectWorld(in.K, in.T_world_camera.inverse(), Vec3(p.x(), p.y(), 0.0));
  EXPECT_TRUE(uv.has_value());
  return {static_cast<int>(std::lround(uv->x() * scale)), static_cast<int>(std::lround(uv->y() * scale))};
}

const cv::Scalar kGreen(40, 170, 40), kYellow(0, 200, 240), kRed(40, 40, 220), kBlue(200, 90, 20), kWhite(255, 255, 255);

class FrameRowAtHeight : public ::testing::TestWithParam<int> {};

TEST_P(FrameRowAtHeight, PanelsShowWhatProjectsWhereItProjects) {
  const int h = GetParam();
  const FrameRowInput in = Input(482, 200);
  FrameRowOptions options;
  options.height = h;
  FrameRowLayout lay;
  const cv::Mat row = DrawFrameRow(in, options, &lay);

  // Sizes: the image scaled to h, two squares of h, 1-pixel rules; notes and legend below; even sides.
  const int image_width = static_cast<int>(std::lround(482.0 * h / 200.0));
  EXPECT_EQ(lay.image_panel, cv::Rect(0, 0, image_width, h));
  EXPECT_EQ(lay.psm_panel, cv::Rect(image_width + 1, 0, h, h));
  EXPECT_EQ(lay.aos_panel, cv::Rect(image_width + h + 2, 0, h, h));
  EXPECT_EQ(row.cols, (image_width + 2 * h + 2 + 1) / 2 * 2);
  EXPECT_EQ(row.rows % 2, 0);
  EXPECT_EQ(row.cols % 2, 0);
  EXPECT_GT(lay.notes.height, 0);
  EXPECT_GT(lay.legend.height, 0);
  EXPECT_LE(lay.legend.y + lay.legend.height, row.rows);

  // Panel 1: the estimate's boundary of wall 0 in its colour, the truth's as a white line.
  const cv::Mat image = row(lay.image_panel);
  const double scale = static_cast<double>(image_width) / 482.0;
  EXPECT_TRUE(ColourNear(image, ImagePoint(in, scale, {4.0, 1.0}), WallColour(0)));
  EXPECT_TRUE(ColourNear(image, ImagePoint(in, scale, {4.0, -1.0}), WallColour(1)));
  EXPECT_TRUE(ColourNear(image, ImagePoint(in, scale, {4.0, 1.3}), kWhite, 1, 20));
  EXPECT_FALSE(ColourNear(image, ImagePoint(in, scale, {4.0, 0.0}), WallColour(0), 2, 40));  // the floor between stays grey
  for (std::size_t i = 0; i < lay.image_labels.size(); ++i)
    for (std::size_t j = i + 1; j < lay.image_labels.size(); ++j) EXPECT_EQ((lay.image_labels[i] & lay.image_labels[j]).area(), 0);
  EXPECT_EQ(lay.image_labels.size(), 2u);

  // Panel 2 (6 m half-width): walls by colour, endpoints by type, the robot blue, the truth light grey beneath.
  const cv::Mat map = row(lay.psm_panel);
  const double s = h / 12.0;
  auto M = [&](double x, double y) { return cv::Point(static_cast<int>(std::lround((x + 6) * s)), static_cast<int>(std::lround((6 - y) * s))); };
  EXPECT_TRUE(ColourNear(map, M(2, 1), WallColour(0), 1));
  EXPECT_TRUE(ColourNear(map, M(2, -1), WallColour(1), 1));
  EXPECT_TRUE(ColourNear(map, M(-3, 1), kGreen, 1, 30));   // dihedral
  EXPECT_TRUE(ColourNear(map, M(-3, -1), kGreen, 1, 30));  // dihedral
  EXPECT_TRUE(ColourNear(map, M(0, 0), kBlue, 1, 30));     // robot
  EXPECT_TRUE(ColourNear(map, M(2, 1.4), UnderlayColour(), 1, 8));  // the truth's wall, outside the estimate's
  EXPECT_TRUE(ColourNear(map, M(2, 0.5), kWhite, 0, 0));            // free space is blank
  EXPECT_FALSE(AnyColour(map, kRed, 20));                          // no indefinite end in view, no star here

  // Panel 3 (3 m half-width): the star: green filled arrow ahead, red behind.
  const cv::Mat star = row(lay.aos_panel);
  const double t = h / 6.0;
  auto S = [&](double x, double y) { return cv::Point(static_cast<int>(std::lround((x + 3) * t)), static_cast<int>(std::lround((3 - y) * t))); };
  EXPECT_TRUE(ColourNear(star, S(0.7, 0), kGreen, 1, 30));
  EXPECT_TRUE(ColourNear(star, S(-0.7, 0), kRed, 1, 30));
  EXPECT_TRUE(ColourNear(star, S(0, 0), kBlue, 1, 30));

  // Notes: dark text; legend: every type's colour.
  const cv::Mat notes = row(lay.notes);
  EXPECT_TRUE(AnyColour(notes, cv::Scalar(30, 30, 30), 20));
  const cv::Mat legend = row(lay.legend);
  for (const cv::Scalar& c : {kGreen, kYellow, kRed, kBlue, UnderlayColour(), WallColour(0), WallColour(1)}) EXPECT_TRUE(AnyColour(legend, c, 12)) << c;
}

INSTANTIATE_TEST_SUITE_P(Heights, FrameRowAtHeight, ::testing::Values(400, 200, 133));

TEST(FrameRow, OwnHeightByDefaultAndRefusesBadInput) {
  const FrameRowInput in = Input(320, 133);
  const cv::Mat row = DrawFrameRow(in);
  EXPECT_EQ(row.cols, 320 + 2 * 133 + 2);
  FrameRowOptions bad;
  bad.height = 10;
  EXPECT_THROW(DrawFrameRow(in, bad), InputError);
  FrameRowInput empty = in;
  empty.image = cv::Mat();
  EXPECT_THROW(DrawFrameRow(empty), InputError);
}

TEST(FrameRow, LongNotesAreCutToTheRow) {
  FrameRowInput in = Input(320, 133);
  in.notes = {std::string(400, 'x')};
  FrameRowLayout lay;
  const cv::Mat row = DrawFrameRow(in, {}, &lay);
  EXPECT_EQ(row.cols, 320 + 2 * 133 + 2);  // the row did not grow
  // The last columns of the notes strip stay white: the text was cut with room to spare.
  const cv::Mat edge = row(cv::Rect(row.cols - 3, lay.notes.y, 3, lay.notes.height));
  EXPECT_FALSE(AnyColour(edge, cv::Scalar(30, 30, 30), 60));
}

}  // namespace
}  // namespace hallway::viz
