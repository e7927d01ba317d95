#pragma once
// The map of ground-wall boundary evidence, accumulated over the whole
// sequence in world coordinates: each frame's boundary candidates
// (engine/vision/boundary_evidence.h) are merged into LINE CLUSTERS, one per
// straight line on the ground with free space on one side. A cluster keeps a
// weighted total-least-squares fit of its line, the intervals along it where
// boundary evidence was seen, and the places where the evidence ended inside
// the image (the only places where a wall can be seen to end).
//
// Clusters are never forgotten: a wall that leaves the view keeps its
// estimate. Which clusters are walls (and which are floor-tile grout or the
// top of a baseboard) is not decided here; that is the hypotheses' work.

#include <span>
#include <string>
#include <vector>

#include "engine/geometry/line2.h"
#include "engine/vision/boundary_evidence.h"

namespace hallway {

struct BoundaryMapOptions {
  // A candidate joins a cluster when its direction is within this angle (rad)
  // of the cluster's, with the same free side ...
  double association_angle = 0.08;
  // ... and both its ends within association_offset (m) + association_px
  // rows of depth resolution there (BoundaryCandidate::metres_per_pixel) of
  // the cluster's line. Measured over the default sequences at 482 x 200, a
  // fixed 6 cm did better than any range-dependent tolerance tried (0.4 and
  // 1.5 rows merged far clutter into the walls); far evidence still counts
  // little, through its weight.
  double association_offset = 0.06;
  double association_px = 0.0;
  // A vertical edge whose lower end lies within this many pixels (at 965
  // wide) of a candidate's end marks that end as a wall's vertical edge.
  // LSD stops a corner's vertical short of the floor line (the skirting,
  // the corner's shading), so a tight join misses most real ends and types
  // them indefinite. Measured over the default and 20 development
  // sequences (6,276 frames), 8 / 20 / 30 / 45 / 60: AOS 53.4 / 58.5 /
  // 63.8 / 66.3 / 65.6%, PSM 16.6 / 16.6 / 16.5 / 16.5 / 15.6%; 45 is best
  // on AOS in both sets without the PSM loss of 60 on the defaults.
  double vertical_join_px = 45.0;
  // Where two faces of a corner look alike LSD sees no vertical edge at a
  // nearer wall's end, but a farther wall's boundary comes out from behind
  // the edge: an end also counts as at a vertical edge when another
  // candidate of the frame has an end within jump_join_px (at 965 wide) of
  // its image column, above it, and farther from the camera on the map by
  // more than jump_ratio of the end's range (a baseboard's top edge lands
  // about 0.1-0.2 of the range behind its wall's foot; a passage beyond an
  // opening's edge lies farther). 0 turns the cue off. Over the 9,141
  // frames at 482 (the defaults, 28 development and 14 rare worlds), PSM /
  // AOS: off 34.5 / 82.8%; join 12 px 36.3 / 85.1%, 24 px 36.3 / 86.1%, 40
  // px 36.1 / 86.0%; at 24 px, ratio 0.15 36.1 / 86.0%, 0.6 36.2 / 85.4%.
  double jump_join_px = 24.0;
  double jump_ratio = 0.3;
  // Evidence intervals of a cluster closer than this (m) along the line join.
  double join_gap = 0.3;
  // Two clusters whose lines are this close (rad, m) and whose evidence
  // overlaps or nearly touches are one.
  double merge_angle = 0.04;
  double merge_offset = 0.05;
  bool IsValid(std::string* why) const;
};

// An interval [lo, hi] along a cluster's direction.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double length() const { return hi - lo; }
};

// A place where boundary evidence of a cluster ended inside the image (not
// cut by the image border, its lower edge or the range), and the camera that
// saw it end there. Most such ends lie at the foot of a vertical image edge
// (a wall's end or corner; at_vertical): only those can make an occluding
// endpoint or say where a wall ends (psm_builder.h). Any end seen inside the
// image says the boundary was seen up to there, which a dihedral corner needs.
struct EndSighting {
  double s = 0.0;  // coordinate along the cluster
  bool is_second = false;  // the evidence ended going along direction() (its second end), else its first
  bool at_vertical = true;  // a vertical edge rose there, or a farther boundary came out from behind it (jump_join_px)
  Vec2 camera = Vec2::Zero();
  int frame = 0;
};

// One sighting of a cluster's evidence: the camera and what it saw (the
// candidate on the map).
struct Sighting {
  Vec2 camera = Vec2::Zero();
  Segment2 seen;
};

struct LineCluster {
  int id = 0;
  Vec2 free_normal = Vec2(1, 0);  // unit, pointing into free space
  double offset = 0.0;            // free_normal . p = offset on the line
  // Direction of a wall segment along the line (free space on its right).
  Vec2 direction() const { return Perp(free_normal); }
  double Coordinate(const Vec2& p) const { return direction().dot(p); }
  Vec2 PointAt(double s) const { return offset * free_normal + s * direction(); }
  Line2 line() const { return Line2::FromNormal(std::atan2(free_normal.y(), free_normal.x()), offset); }
  double Distance(const Vec2& p) const { return free_normal.dot(p) - offset; }  // > 0 on the free side

  std::vector<Interval> support;  // sorted, disjoint
  std::vector<EndSighting> ends;  // sorted by s (a refit shifts them all alike)
  // The end sightings with s within reach of s.
  std::span<const EndSighting> EndsNear(double s, double reach) const;
  std::vector<Sighting> sightings;  // the latest kSightings, oldest first
  static constexpr std::size_t kSightings = 12;
  int observations = 0;  // candidates merged in
  int alike_observations = 0;  // of them, with both sides alike in the image (BoundaryCandidate::sides_alike)
  int band_top_observations = 0;  // of them, seen as the top of a band (BoundaryCandidate::band_top)
  int frames = 0;        // distinct frames that saw it
  int first_frame = 0;
  int last_frame = -1;
  double supported_length() const;

  // Weighted sums of the points of the fit (relative to `origin`, for conditioning).
  Vec2 origin = Vec2::Zero();
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  // The standard error (m) of the fitted line at the ends of its evidence:
  // a candidate weighs its length over its depth variance, so the fit's
  // offset error is 1 / sqrt(sw), and its turn about the middle doubles it
  // at the ends of evenly spread evidence. A far wall seen a few times is
  // placed to decimetres, a near one to millimetres.
  double EndSigma() const;
};

class BoundaryMap {
 public:
  explicit BoundaryMap(const BoundaryMapOptions& options = {});

  // Merges one frame's candidates. Returns the ids of clusters merged away
  // this frame as (from, into) pairs, so that decisions about them follow.
  // image_scale: the image width / 965 (pixel options are given at 965 wide).
  std::vector<std::pair<int, int>> Add(int frame, const FrameBoundaries& boundaries, double image_scale = 1.0);

  // Sorted by id (new clusters take the next id; merges keep the order).
  const std::vector<LineCluster>& clusters() const { return clusters_; }
  const LineCluster* Find(int id) const;  // O(log n)

 private:
  void AddToCluster(LineCluster& c, const BoundaryCandidate& cand, const FrameBoundaries& frame_evidence, int frame, double weight,
                    double vertical_join, double jump_join);
  void Refit(LineCluster& c) const;
  // Merges the pairs of clusters that have become one line. Only pairs with
  // a dirty member can have become one since the last pass: a pair of
  // unchanged clusters was compared before, with the same outcome. Dirty:
  // added to this frame, or grown by a merge in the last pass (after which
  // some of its pairs were compared with its older state).
  std::vector<std::pair<int, int>> MergeClusters();

  BoundaryMapOptions options_;
  std::vector<LineCluster> clusters_;
  std::vector<int> dirty_;  // ids, sorted
  int next_id_ = 0;
};

// Adds [lo, hi] to sorted disjoint intervals, joining those within gap.
void AddInterval(std::vector<Interval>* intervals, Interval in, double gap);

// `from` less `cut` (both sorted, disjoint).
std::vector<Interval> Subtract(const std::vector<Interval>& from, const std::vector<Interval>& cut);

}  // namespace hallway
