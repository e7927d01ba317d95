#include "engine/vision/boundary_evidence.h"

#include <gtest/gtest.h>

#include "engine/geometry/pose2.h"

#include <opencv2/core.hpp>

namespace hallway {
namespace {

// A level camera 1 m up at the origin, looking along +x (965 x 400, 82 deg).
struct View {
  PinholeIntrinsics K = PinholeIntrinsics::Default();
  Isometry3 T_world_camera = CameraPoseOnRobot(Pose2{0.0, 0.0, 0.0}, CameraMount{});
  Vec2 Pixel(const Vec2& ground) const { return *K.Project(T_world_camera.inverse() * Vec3(ground.x(), ground.y(), 0.0)); }
  // Where the ground is seen at the lower edge's row, straight ahead: fy h / (height - cy).
  double LowerEdgeRange() const { return K.fy * 1.0 / (K.height - K.cy); }
};

BoundaryCandidate Only(const FrameBoundaries& b) {
  EXPECT_EQ(b.candidates.size(), 1u);
  return b.candidates.front();
}

// The near end of a side wall's foot, which LSD stopped 10 px above the lower
// edge, is carried on along the foot to the lower edge: the wall is seen
// from there, 0.5 m nearer than where LSD stopped.
TEST(EngineBoundaryEvidence, AFootStoppedShortOfTheLowerEdgeIsCarriedOnToIt) {
  const View v;
  const double wall_y = -1.35;  // a wall 1.35 m to the right
  // The foot's pixel 10 rows above the lower edge, and one 8 m ahead.
  const double x_near = v.K.fy * 1.0 / (v.K.height - 10.0 - v.K.cy);
  const ImageSegment foot{v.Pixel({8.0, wall_y}), v.Pixel({x_near, wall_y})};
  ASSERT_NEAR(foot.b.y(), v.K.height - 10.0, 1e-9);

  const BoundaryCandidate c = Only(ExtractBoundaries({foot}, v.K, v.T_world_camera));
  const Vec2 near = (c.map.a.x() < c.map.b.x()) ? c.map.a : c.map.b;
  EXPECT_NEAR(near.y(), wall_y, 1e-9);  // still on the wall's line
  EXPECT_NEAR(near.x(), v.LowerEdgeRange(), 1e-9);
  EXPECT_GT(x_near - near.x(), 0.1);

  BoundaryOptions off;
  off.extend_to_lower_edge = false;
  const BoundaryCandidate kept = Only(ExtractBoundaries({foot}, v.K, v.T_world_camera, off));
  EXPECT_NEAR(std::min(kept.map.a.x(), kept.map.b.x()), x_near, 1e-9);
}

// Only an end the lower edge cut is carried on: not one seen inside the
// image, and not one whose line leaves through a side border (an end there
// may be a corner just inside the margin, and the line would run past it).
TEST(EngineBoundaryEvidence, EndsSeenInsideOrCutByASideBorderStayWhereLsdEndedThem) {
  const View v;
  const double wall_y = -1.35;
  const double x_inside = v.K.fy * 1.0 / (v.K.height - 60.0 - v.K.cy);  // 60 rows up: beyond the 40 px margin
  const BoundaryCandidate inside = Only(ExtractBoundaries({{v.Pixel({8.0, wall_y}), v.Pixel({x_inside, wall_y})}}, v.K, v.T_world_camera));
  EXPECT_NEAR(std::min(inside.map.a.x(), inside.map.b.x()), x_inside, 1e-9);
  EXPECT_TRUE(inside.end_inside[0] && inside.end_inside[1]);

  // A far wall's foot across the view, 6 m ahead, ending 20 px from the left
  // border and 30 px from the lower edge's corner: level in the image, it
  // meets the left border, never the lower edge.
  const double row = v.K.cy + v.K.fy * 1.0 / 6.0;
  const ImageSegment across{{20.0, row}, {600.0, row}};
  const BoundaryCandidate far = Only(ExtractBoundaries({across}, v.K, v.T_world_camera));
  const Vec2 left_end = far.map.a.y() > far.map.b.y() ? far.map.a : far.map.b;
  const Vec2 expected = v.Pixel(left_end);
  EXPECT_NEAR(expected.x(), 20.0, 1e-6);

  // Falling to the lower left, 10 rows above the lower edge and 10 columns
  // from the left border: carried on, it would leave through the side 22 px
  // before it met the lower edge, so the end stays.
  const ImageSegment corner{{10.0, v.K.height - 10.0}, {300.0, v.K.height - 100.0}};
  const BoundaryCandidate side = Only(ExtractBoundaries({corner}, v.K, v.T_world_camera));
  const Vec2 low_end = v.Pixel(side.map.a.norm() < side.map.b.norm() ? side.map.a : side.map.b);
  EXPECT_NEAR(low_end.x(), 10.0, 1e-6);
  EXPECT_NEAR(low_end.y(), v.K.height - 10.0, 1e-6);
}

// A candidate whose two sides look alike in the frame (a floor line) is
// marked; the foot of the wall, floor below and wall above, is not; and
// alike_contrast 0 marks none.
TEST(EngineBoundaryEvidence, ACandidateWithTheFloorOnBothSidesIsMarkedAlike) {
  const View v;
  // The wall's foot 4 m ahead, a floor joint 3 m ahead, both across the view.
  const double foot_row = v.Pixel({4.0, 0.0}).y();
  cv::Mat gray(v.K.height, v.K.width, CV_8UC1);
  cv::RNG rng(3);
  for (int r = 0; r < gray.rows; ++r)
    for (int c = 0; c < gray.cols; ++c)
      gray.at<unsigned char>(r, c) = cv::saturate_cast<unsigned char>((r < foot_row ? 170.0 : 110.0) + rng.gaussian(5.0));
  const ImageSegment foot{v.Pixel({4.0, 1.0}), v.Pixel({4.0, -1.0})};
  const ImageSegment joint{v.Pixel({3.0, 0.8}), v.Pixel({3.0, -0.8})};
  FrameBoundaries b = ExtractBoundaries({foot, joint}, v.K, v.T_world_camera);
  ASSERT_EQ(b.candidates.size(), 2u);
  MarkSurfaces(gray, v.K, BoundaryOptions{}, b);
  for (const BoundaryCandidate& c : b.candidates) EXPECT_EQ(c.sides_alike, c.range < 3.5) << "candidate at " << c.range << " m";
  BoundaryOptions off;
  off.alike_contrast = 0.0;
  FrameBoundaries none = ExtractBoundaries({foot, joint}, v.K, v.T_world_camera);
  MarkSurfaces(gray, v.K, off, none);
  for (const BoundaryCandidate& c : none.candidates) EXPECT_FALSE(c.sides_alike);
}

// A wall 4 m ahead with a dark baseboard: its top edge stands on the foot
// (the band between them looks the same from both, the floor below the
// foot differs), so the top is marked a band's top and the foot is not;
// nor is the foot made one by a floor joint just in front of it (the floor
// lies on both sides of the joint).
TEST(EngineBoundaryEvidence, TheTopOfABaseboardIsMarkedTheTopOfABandItsFootIsNot) {
  const View v;
  const double foot_row = v.Pixel({4.0, 0.0}).y();
  const double top_row = foot_row - 14.0;  // 0.1 m at 4 m is 14 rows at 965 x 400
  cv::Mat gray(v.K.height, v.K.width, CV_8UC1);
  cv::RNG rng(5);
  for (int r = 0; r < gray.rows; ++r)
    for (int c = 0; c < gray.cols; ++c) {
      const double base = r >= foot_row ? 120.0 : r >= top_row ? 60.0 : 180.0;
      gray.at<unsigned char>(r, c) = cv::saturate_cast<unsigned char>(base + rng.gaussian(5.0));
    }
  const ImageSegment foot{{300.0, foot_row}, {660.0, foot_row}};
  const ImageSegment top{{300.0, top_row}, {660.0, top_row}};
  const ImageSegment joint{{300.0, foot_row + 12.0}, {660.0, foot_row + 12.0}};
  FrameBoundaries b = ExtractBoundaries({foot, top, joint}, v.K, v.T_world_camera);
  ASSERT_EQ(b.candidates.size(), 3u);
  MarkSurfaces(gray, v.K, BoundaryOptions{}, b);
  for (const BoundaryCandidate& c : b.candidates) {
    const double row = 0.5 * (c.image.a.y() + c.image.b.y());
    EXPECT_EQ(c.band_top, row < foot_row - 1.0) << "candidate at row " << row;
    EXPECT_EQ(c.sides_alike, row > foot_row + 1.0) << "candidate at row " << row;
  }
  BoundaryOptions off;
  off.band_height = 0.0;
  FrameBoundaries none = ExtractBoundaries({foot, top}, v.K, v.T_world_camera);
  MarkSurfaces(gray, v.K, off, none);
  for (const BoundaryCandidate& c : none.candidates) EXPECT_FALSE(c.band_top);
}

}  // namespace
}  // namespace hallway

