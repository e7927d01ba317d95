#pragma once
// The ground-plane map figure in the seed's style (figures 2 and 5): wall
// segments, endpoints coloured by type (green dihedral, yellow occluding,
// red hollow indefinite), the robot, its field of interest, the gateways
// and the star of arrows by opportunity type (filled: full knowledge,
// hollow: incomplete; green navigable, yellow potential, red unnavigable)
// labelled "path/direction", and a scale bar. A pure function: the same
// inputs give the same pixels. The map's +y is up in the image.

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

  bool IsValid(std::string* why) const;
};

// A BGR 8-bit image. aos and robot may be null (a map of the Psm alone);
// the star is drawn only with a robot. Throws InputError on invalid options.
cv::Mat DrawMapFigure(const Psm& psm, const Aos* aos, const Pose2* robot, const MapFigureOptions& options = {});

}  // namespace hallway
