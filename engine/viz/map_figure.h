#pragma once
// The ground-plane map figure in the seed's style (figures 2 and 5): wall
// segments, endpoints coloured by type (green dihedral, yellow occluding,
// red hollow indefinite), the robot, its field of interest, the gateways
// and the star of arrows by opportunity type (filled: full knowledge,
// hollow: incomplete; green navigable, yellow potential, red unnavigable)
// labelled "path/direction", and a scale bar. A pure function: the same
// inputs give the same pixels. The map's +y is up in the image.
//
// The options beyond the defaults draw the panels of `hallway viz` (the
// seed's figures 5 to 8): each wall in its own colour with its index, a
// truth Psm in light grey beneath, the star left out (the PSM panel) or
// kept (the AOS panel), labels that never overlap, a font for small
// panels; DrawMapLegend says what each colour and arrow means.

#include <opencv2/core.hpp>

#include "engine/geometry/pose2.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway {

struct MapFigureOptions {
  // Image scale (pixels per metre) before the max_size cap.
  double pixels_per_metre = 40.0;
  // Longest image side (pixels): the scale shrinks to fit.
  int max_size = 1400;
  // > 0: show only this square half-width (m) around the robot (needs a
  // robot); 0: fit every wall, the robot and the gateways.
  double view_radius = 0.0;
  // Blank border around the fitted content (m).
  double margin = 1.0;
  // Length (m) of the star's arrows from the robot.
  double arrow_length = 1.5;
  // Radius (m) of the field of interest drawn around the robot; 0: none.
  double field_radius = 4.0;
  // Draw each gateway segment (pink, as in the seed's figure 3).
  bool draw_gateways = true;
  // Draw the star of arrows and their labels (needs aos and robot).
  bool draw_star = true;
  // Each wall in its own colour (WallColour) with its id beside it;
  // false: every wall dark grey, no index.
  bool wall_colours = false;
  // Draw the "at a place, N path(s)" line (with an aos) and the scale bar.
  bool draw_summary = true;
  // Hershey font scale of the labels.
  double font_scale = 0.5;
  // Place labels so that none overlaps another, the robot or the summary
  // (engine/viz/label_placer.h); a label with no free place is left out.
  bool avoid_overlaps = false;

  bool IsValid(std::string* why) const;
};

// A BGR 8-bit image. aos and robot may be null (a map of the Psm alone);
// the star is drawn only with a robot. `underlay` (may be null), e.g. the
// truth, is drawn in light grey beneath the walls. Throws InputError on
// invalid options.
cv::Mat DrawMapFigure(const Psm& psm, const Aos* aos, const Pose2* robot, const MapFigureOptions& options = {}, const Psm* underlay = nullptr);

// The colour (BGR) of the k-th wall of a Psm (its place in psm.walls, so
// that the walls of one picture differ while there are at most ten) in the
// figures that colour walls: the map's PSM panel and the image's projected
// boundaries. The wall's id is written beside it.
cv::Scalar WallColour(int k);
// Light grey of a truth drawn beneath an estimate.
cv::Scalar UnderlayColour();

// A white strip `width` pixels wide that says what the figures' colours and
// arrows mean: wall colours and indices, the truth in light grey, the
// three endpoint types, the robot, and the arrows (filled: full knowledge,
// hollow: incomplete; green navigable, yellow potential, red unnavigable)
// with their "path/direction" label. Items wrap onto as many lines as
// needed; none overlaps another.
cv::Mat DrawMapLegend(int width, double font_scale = 0.5);

}  // namespace hallway
