#pragma once
// The Bayesian filter over qualitatively distinct PSM hypotheses.
//
// The qualitative choices. Boundary clusters (engine/hypotheses/boundary_map.h)
// old and long enough to matter are grouped into SLOTS: clusters that
// compete for one wall (parallel, same free side, overlapping, less than
// slot_offset apart: a wall's foot, the top of its baseboard, a floor-tile
// joint in front of it). A slot's alternatives are "no wall" or one of its
// members; a hypothesis picks one alternative per slot, and its PSM is
// BuildPsm of the picked clusters (engine/hypotheses/psm_builder.h). New
// clusters add alternatives, new slots new choices: the children of the
// current hypotheses, describing the same scene in more detail. Members
// on one line within their fits' errors that the tracks weigh alike are
// equivalent: the best measured of them stands for them all.
//
// The posterior. The joint space is a product of slots; the filter keeps it
// factorised, one log-likelihood ratio per alternative,
//   A_c = sum over frames of  tempering * [log p(tracks | slot = c, rest = MAP)
//                                         - log p(tracks | slot = none, rest = MAP)],
// the coordinate-wise (Gibbs-like) update of each slot's choice in the
// context of the maximum a posteriori choice of the others. Only tracks whose
// map ray crosses a member (up to where the ray meets the ground, and
// corner_snap beyond the member's ends, where its corners move its
// neighbours' ends) can tell it from no wall, so A_c sums over those alone
// (engine/hypotheses/track_likelihood.h). log posterior of a
// hypothesis = sum over its picks of (prior + A). Nothing is pruned: every
// alternative keeps its evidence, so an opening far ahead that shows no
// parallax yet is never lost; the summary reports the best few joint
// hypotheses (the MAP and its nearest rivals, one slot flipped each).
//
// Occlusion: boundary evidence is evidence of a wall only where it was
// visible. A member whose sightings mostly lie behind another wall of the
// MAP with at least its evidence, as seen from the cameras that made them
// (an edge of the nearer wall's own texture below the horizon,
// back-projected onto the ground beyond it, which may start on the wall's
// foot), is no wall: no track could ever refute a wall that stays hidden.
// A weaker wall in front hides nothing (it is the one in doubt).
//
// The prior of a member: wall_log_prior (boundary evidence is evidence of a
// wall), plus short_log_prior when its evidence is short, plus
// untested_log_prior when the tracks have never tested it, plus
// alike_log_prior when most of its sightings had the same surface on both
// sides in the image, plus band_top_log_prior (against the other members
// only) when most were the top of a band, plus foot_log_prior for the member the geometry prefers (the farther
// line, which bounds the free space, unless the two are closer than
// baseboard_gap, where the nearer is the foot and the farther the top of
// the baseboard). "No wall" has prior 0.

#include <map>
#include <string>
#include <vector>

#include "engine/hypotheses/boundary_map.h"
#include "engine/hypotheses/psm_builder.h"
#include "engine/hypotheses/track_likelihood.h"

namespace hallway {

class AlternativeCache;

struct FilterOptions {
  // A cluster may be picked as a wall once seen in this many frames over
  // this length (m) ...
  int min_cluster_frames = 4;
  double min_cluster_length = 1.0;
  // ... and is weighed (joins a slot, gathers evidence) from this many
  // frames, so that a line the tracks refute is refuted before it can be
  // picked. At most min_cluster_frames. Measured over the default and 12
  // development sequences, 3 against 2 and 4: development set PSM 9.7%
  // (10.1%, 5.5%), AOS 51.0% (49.4%, 49.6%); defaults PSM 24.0% (23.2%,
  // 24.8%), AOS 53.1% (49.4%, 52.8%). 3 is best on AOS in both sets.
  int min_evidence_frames = 3;
  // At the start of the stream, fewer frames than those two have been
  // seen: a cluster seen in every frame so far may be weighed and picked,
  // so the MAP of the first frames is the prior's best on what has been
  // seen (no track pairs exist before likelihood.frame_gap frames anyway).
  // Off, the first min_cluster_frames - 1 frames have no wall at all.
  // Measured on 2026-12-25 (docs/engine.md): the 9,141 frames at 482, PSM
  // / AOS 38.3 / 86.8% off, 38.5 / 87.7% on.
  bool pick_from_start = true;
  // Slot: clusters within slot_angle (rad) and slot_offset (m) whose
  // evidence overlaps by slot_overlap (m, or half the shorter). Parallel
  // lines up to 1.5 m apart compete for one wall: the foot, a baseboard's
  // top, a floor joint in front, and the texture of the wall back-projected
  // up to a metre or more behind it. Measured over the defaults and a
  // 28-world development sweep (6,672 frames), with the seen-through test:
  // 0.8 / 1.5 / 2.0 m gave PSM 18.5 / 19.5 / 19.6%, AOS 63.3 / 64.4 / 64.0%.
  double slot_angle = 0.12;
  double slot_offset = 1.5;
  double slot_overlap = 0.3;
  // Two slot members closer than this (m): the nearer is the wall's foot.
  double baseboard_gap = 0.3;
  // The MAP's walls take their baseboard's evidence past their far ends
  // (BaseboardEvidence): far away a wall's foot and its baseboard's top
  // are a pixel apart, and LSD follows one or the other, so the foot's
  // evidence stopped short while the top's went on. Only the reported MAP:
  // built into every hypothesis, it changed which lines won slots.
  // Measured on 2026-12-25 (docs/engine.md), PSM / AOS: the 9,141 frames
  // at 482, 47.1 / 89.7% off, 47.7 / 89.7% on; the 8,111 at 965, 50.6 /
  // 89.5% -> 50.7 / 89.5%; the bench unchanged.
  bool borrow_baseboard = true;
  // Log priors of a member being the slot's wall, against "no wall".
  double wall_log_prior = 2.0;
  double foot_log_prior = 1.0;
  // A member whose evidence is shorter than short_length (m) has
  // short_log_prior added to its prior: a short line that no track refutes
  // is mostly texture (a floor joint seen end on, a door's edge, a line
  // rising from a wall's foot), which the tracks can hardly weigh, and a
  // wall that short is rare. So it needs that much evidence of the tracks
  // to be picked. Measured on 2026-12-24 (docs/engine.md).
  double short_length = 2.0;
  double short_log_prior = -5.0;
  // A member whose evidence no track has moved in untested_frames frames of
  // track pairs in which it was weighed has untested_log_prior added to its
  // prior: the
  // tracks that cross a wall's line (its texture below the horizon, the
  // floor seen past it) test every wall in view, so a line they never reach
  // is mostly no wall (a floor joint far down a side corridor, seen through
  // its opening): at 482, after the 8th frame, 45 of the 479 MAP walls that
  // had never moved their evidence matched a truth wall, 434 matched none.
  // Frames without track pairs (the first of the stream) do not count.
  // 0 frames turn it off. Measured on 2026-12-25 (docs/engine.md), PSM /
  // AOS: the 9,141 frames at 482, 43.7 / 89.0% off, 45.0 / 89.0% at 3 and
  // 5 frames, 44.9 / 89.0% at 10; the 8,111 at 965, 47.1 / 88.6% off,
  // 47.6 / 88.6% at 5.
  int untested_frames = 5;
  double untested_log_prior = -4.0;
  // A member most of whose sightings had both sides alike in the image
  // (a line on one surface: a floor joint, the floor seen on across an
  // opening; engine/vision/side_contrast.h) has alike_log_prior added to
  // its prior. It can tell a floor line from a wall's foot in the first
  // frames, before any track has moved. Measured on 2026-12-25
  // (docs/engine.md), PSM / AOS over the 9,141 frames at 482: 47.7 / 89.7%
  // without, 47.9 / 90.8% at -4, 47.7 / 90.9% at -6; the 8,111 at 965
  // 50.7 / 89.5% -> 51.3 / 90.3% at -4.
  double alike_log_prior = -4.0;
  // A member most of whose sightings were the top of a band standing on
  // another line just below it in the image (a baseboard's top edge, which
  // at range back-projects far behind its foot; BoundaryCandidate::band_top)
  // has band_top_log_prior added to its prior against the slot's other
  // members, not against "no wall" (BestMember). Measured on 2026-12-25
  // (docs/engine.md), PSM / AOS over the 9,141 frames at 482: 47.9 / 90.8%
  // without, 48.8 / 90.8% at -8, 49.3 / 90.9% at -40; the 8,111 at 965
  // 51.3 / 90.3% -> 52.7 / 90.4% at -40.
  double band_top_log_prior = -40.0;
  // A member is hidden when more than this fraction of its sightings lie
  // behind another MAP wall by more than occlusion_margin (m).
  double hidden_fraction = 0.5;
  double occlusion_margin = 0.15;
  // Evidence is seen through where sightings of other MAP walls with more
  // evidence than the member were made along rays that cross it (less
  // seen_through_margin, m, at each end of its evidence) more than
  // occlusion_margin before they reached what they saw: a wall there would
  // have hidden them. Crossings within 2 seen_through_width (m) of each
  // other form one stretch, which reaches seen_through_width past its
  // outer crossings; a stretch that at least seen_through_sightings
  // sightings crossed is no wall. A member with at least
  // seen_through_fraction of its evidence seen through (unless the tracks
  // support it, below), or less than min_cluster_length left, is no wall
  // at all (a floor line); otherwise
  // its walls are built without those stretches (a floor joint across an
  // opening that continues a wall's foot leaves the opening open). Over
  // the defaults and the development sweep (6,472 frames), against
  // rejecting a member at any 2 crossing sightings (PSM 24.8%, AOS 76.4%):
  // fraction 0.1 / 0.2 / 0.3 / 0.5 gave PSM 24.8 / 24.8 / 24.3 / 23.5%,
  // AOS 77.0 / 77.7 / 76.8 / 75.3%; with the 1 m left alone 23.1% / 73.6%
  // (patchy crossings left floor lines standing). 0 sightings turn the
  // test off. A member the tracks support by more than
  // seen_through_keep_evidence nats is a wall whatever share of it was seen
  // through, and is only cut: a side wall whose foot a floor joint
  // continues across a wide opening (a cross corridor's far wall, cut by
  // the corridor that goes on) had more than a fifth of its line crossed
  // and was lost whole, and a line behind it took its place. Measured on
  // 2026-12-25 (docs/engine.md), at 100 / 300 / 1000 nats: the 9,141
  // frames at 482, PSM / AOS 38.2 / 86.7% without, 38.3 / 86.7%, 38.3 /
  // 86.8%, 38.3 / 86.8%; the 8,111 at 965 46.0 / 87.7% without, 46.4 /
  // 87.4%, 46.4 / 87.7%, 46.3 / 87.7%.
  // Floor lines are seen past too. A member found seen through whole (as
  // last tested) that the tracks refute as a wall (evidence below
  // -floor_line_evidence nats) is ground texture, a joint running along
  // the corridor, and the sight lines to it crossed free space as those to
  // a wall did: a line across the corridor far ahead that the tracks cannot
  // weigh (a floor joint 7 m ahead taken for a wall with two occluding
  // ends) is seen through where the joint was seen beyond it. Such a sight
  // line counts only where what it saw lies behind the member's line by
  // occlusion_margin (across it: a joint's end at a wall's foot, seen at a
  // grazing angle, lies farther than the wall along the sight line), where
  // it crosses the member's evidence at least floor_line_margin (m) inside
  // its ends (a joint continuing a wall's foot past its end grazes the end
  // of the wall across), where it crossed no other wall of the MAP first,
  // and only for a floor line at least min_corner_angle from the member's
  // direction (a wall's own texture, back-projected behind it, runs
  // parallel to it, and the walk along the wall can make it a line the
  // tracks refute). A stretch reaches floor_line_width (m) past a floor
  // line's outer crossings, seen_through_width past a wall's: a floor
  // line's cut moved an opening's occluding end 0.35 m into its wall at 0.4.
  // Measured on 2026-12-25 (docs/engine.md): the 9,141 frames at 482, PSM
  // / AOS, 38.1 / 86.1% without, 38.2 / 86.7% with; the 8,111 at 965 45.3
  // / 86.6% -> 46.0 / 87.7%; width 0.1 / 0.4, 38.2 / 86.6% and 38.2 /
  // 86.4% at 482, 45.7 / 87.3% and 45.8 / 87.5% at 965; at width 0.4,
  // margin 0.1 / 0.5, 37.2 / 84.8% and 38.1 / 86.7% at 482.
  bool floor_lines = true;
  double floor_line_evidence = 0.0;
  double floor_line_margin = 0.3;
  double floor_line_width = 0.2;
  int seen_through_sightings = 2;
  double seen_through_margin = 0.1;
  double seen_through_width = 0.4;
  double seen_through_fraction = 0.2;
  double seen_through_keep_evidence = 300.0;
  // Only clusters with evidence within context_radius (m) of the camera are
  // weighed and tested for being hidden, against the MAP walls of the
  // slots near it; a cluster farther away keeps its evidence and its hidden
  // test until the camera comes back (the boundary evidence reaches 10 m,
  // so no track of this frame can tell its alternatives apart). This keeps
  // a frame's work bounded by what is near, not by the length of the
  // sequence.
  double context_radius = 20.0;
  // Walls beside a slot's pick. A slot chains lines a few degrees and a
  // floor joint apart, so it can hold two real walls that do not compete:
  // the two faces of a fork's tip, a far wall and the near wall of the
  // same side chained by the floor's joints between them. With
  // extra_walls, a member that competes directly with neither the slot's
  // pick nor another extra is a wall too when the tracks weigh it beside
  // the MAP (the pick, the extras and the other slots' walls in place) at
  // more than extra_min_evidence nats: what it explains that the MAP does
  // not, summed over the frames it was weighed in, including those in
  // which it was the pick itself (a wall overtaken as the pick by a
  // stronger one it does not compete with keeps what it explained). A line
  // behind the pick explains nothing beside it; one in front hides what
  // the pick explained. Measured on 2026-12-22 (docs/engine.md): 20 / 200
  // / 300 / 500 / 1000 / 2000 nats.
  bool extra_walls = true;
  double extra_min_evidence = 500.0;
  // Equivalent members. The parallel lines of one wall that the map keeps
  // apart (a far wall's first sightings, decimetres off and turned, and
  // the line its nearer sightings found) explain the same tracks alike, so
  // which of them scores best is noise. The slot's pick stands for every
  // member whose evidence ends lie within equivalent_sigmas of their summed
  // standard errors (LineCluster::EndSigma) of its line and whose score is
  // within equivalent_margin nats of the pick's: of those, the one measured
  // best (EndSigma less by a factor equivalent_precision at least) is the
  // wall. 0 sigmas turn it off. Measured on 2026-12-25 (docs/engine.md),
  // PSM / AOS. The 9,141 frames at 482: 38.5 / 87.7% without; at 2
  // sigmas and 50 nats, precision 3.2 / 2 / 1.4 / 1.22 gave 39.4 / 88.4%,
  // 40.6 / 88.7%, 42.5 / 89.0%, 43.3 / 89.0%; at 1.22, 2.5 / 3 / 4 sigmas
  // 43.7 / 89.0%, 43.7 / 89.0%, 43.8 / 89.1%; at 3 sigmas, precision 1.0 /
  // 1.1 / 1.2 / 1.5 43.7 / 89.0%, 43.7 / 88.9%, 43.7 / 89.0%, 42.6 /
  // 88.9%; at 2 sigmas and precision 2, margin 20 / 50 / 100 39.7 / 87.9%,
  // 40.6 / 88.7%, 40.5 / 88.9%, and unbounded (precision 3.2) 38.8 /
  // 87.9%; at 3 sigmas and precision 1.2, margin 30 / 100 43.7 / 88.8%,
  // 43.6 / 89.1%. The 8,111 frames at 965: 46.4 / 88.5% without, 46.9 /
  // 88.6% at 2 sigmas, 47.1 / 88.6% at 3 (precision 1.22 and 1.2 alike).
  double equivalent_sigmas = 3.0;
  double equivalent_precision = 1.2;
  double equivalent_margin = 50.0;
  // Joint hypotheses reported (the MAP and its nearest rivals).
  int reported_hypotheses = 5;
  bool IsValid(std::string* why) const;
};

// Why the filter holds a cluster to be a wall or not, for diagnostics.
struct ClusterVerdict {
  int id = 0;
  int slot = 0;          // index of its slot (Explain lists weighed clusters only)
  bool eligible = false; // may be picked
  bool hidden = false;   // behind another MAP wall
  bool picked = false;   // a wall of the MAP
  double prior = 0.0;
  double evidence = 0.0;  // A_c
  double beside = 0.0;    // its evidence beside the slot's MAP walls (extra_walls)
};

// One joint hypothesis: a pick per slot.
struct Hypothesis {
  std::vector<int> walls;       // picked cluster ids, sorted
  double log_posterior = 0.0;   // relative to "no wall anywhere"
  int flipped_cluster = -1;     // the rival of the MAP: the cluster whose slot it changes (-1: the MAP)
};

class HypothesisFilter {
 public:
  HypothesisFilter(const FilterOptions& filter = {}, const PsmBuilderOptions& builder = {}, const LikelihoodOptions& likelihood = {});

  // One frame: follows the map's merges, regroups the slots, weighs each
  // slot near `camera` (its map position) by `pairs` against the MAP of
  // the others near it.
  void Step(const BoundaryMap& map, const std::vector<std::pair<int, int>>& merges, const PinholeIntrinsics& K, const TrackPairs& pairs,
            const Vec2& camera);

  // The best joint hypotheses, the MAP first.
  const std::vector<Hypothesis>& hypotheses() const { return hypotheses_; }
  const Psm& BestPsm() const { return best_psm_; }
  // exp(log posterior) normalised over the reported hypotheses.
  std::vector<double> Probabilities() const;
  // Slots and alternatives currently held.
  int slots() const { return static_cast<int>(slots_.size()); }
  int alternatives() const;
  // A_c of a cluster (0 when it has no evidence yet).
  double Evidence(int cluster) const;
  // Every weighed cluster's standing, by slot.
  std::vector<ClusterVerdict> Explain() const;
  // The hypothesis set near the camera as walls: every wall some hypothesis
  // may pick (each pickable member of a near slot, as BuildPsm draws it
  // alone), so that a scorer can ask whether the set holds the truth's walls.
  Psm HypothesisSet(const BoundaryMap& map) const;

 private:
  struct Slot {
    std::vector<const LineCluster*> members;
    int preferred = -1;  // index into members
    // Which members have evidence within context_radius of this frame's
    // camera (a slot along a long wall chains far members too), and whether any.
    std::vector<bool> member_near;
    bool near = false;
  };
  void Regroup(const BoundaryMap& map, const Vec2& camera);
  double Prior(const Slot& slot, std::size_t member) const;
  // Whether a member is old and long enough to be picked, hidden behind
  // another MAP wall this frame, and so may be picked (eligible, not hidden).
  bool Eligible(const LineCluster& member) const;
  bool Hidden(const LineCluster& member) const;
  // Whether no track moved its evidence in untested_frames frames of track pairs.
  bool Untested(int cluster) const;
  // The frames a cluster needs to have been seen in, for `wanted` frames
  // (pick_from_start: no more than the filter has stepped).
  int FramesNeeded(int wanted) const;
  bool Pickable(const LineCluster& member) const;
  // Whether a cluster was seen through whole when last tested (a floor line
  // when the tracks refute it too).
  bool IsFloorLine(int cluster) const;
  // A member's score: its prior plus its evidence.
  double Score(const Slot& s, std::size_t member) const;
  // A slot's best-scoring pickable member and its score ("no wall": -1, 0).
  struct SlotChoice {
    int best = -1;
    double score = 0.0;
  };
  // The slot has a wall when a pickable member scores above "no wall"
  // without its band_top_log_prior (a band's top is evidence of the wall
  // it stands on); the best by its full score is picked.
  SlotChoice BestMember(const Slot& s) const;
  double BandTopPrior(const LineCluster& m) const;
  // Whether a member other than the choice's best lies on its line within
  // their summed errors and scores within equivalent_margin of it
  // (equivalent_sigmas): one hypothesis with it.
  bool Equivalent(const Slot& s, const SlotChoice& choice, std::size_t member) const;
  // The member that stands for the choice: its best, or the best measured
  // equivalent (by equivalent_precision at least).
  int Representative(const Slot& s, const SlotChoice& choice) const;
  // The MAP pick of each slot (-1: no wall); NearPicks: of the slots near
  // the camera only.
  std::vector<int> Picks() const;
  std::vector<int> NearPicks() const;
  std::vector<int> WallsOf(const std::vector<int>& picks) const;
  // Per slot, the extra walls (member indices) beside each pick; and the
  // walls of picks with those extras, but for slot `except` (-1: none).
  std::vector<std::vector<int>> Extras(const std::vector<int>& picks) const;
  std::vector<int> WallsWith(const std::vector<int>& picks, const std::vector<std::vector<int>>& extras, int except) const;
  double Beside(int cluster) const;
  // Marks the members of near slots hidden behind other near walls of the
  // MAP, or seen through: crossed by the sight lines to them.
  void FindHidden(const BoundaryMap& map, AlternativeCache& cache);
  // The stretches of the member's evidence seen through past `walls` (those
  // with more evidence than it) or `floor_lines` (sorted, disjoint).
  std::vector<Interval> SeenThrough(const BoundaryMap& map, const LineCluster& member, const std::vector<int>& walls,
                                    const std::vector<int>& floor_lines) const;
  // The MAP and its rivals, and the MAP's PSM.
  void Report(const BoundaryMap& map, AlternativeCache& cache);
  // Of `walls` (sorted cluster ids), the evidence each takes from its
  // baseboard (BorrowedEvidence): a member of its slot lying behind it by at
  // most baseboard_gap along at least half of it, as its sightings saw it
  // past the wall's far end.
  BorrowedEvidence BaseboardEvidence(const std::vector<int>& walls) const;

  FilterOptions options_;
  PsmBuilderOptions builder_;
  LikelihoodOptions likelihood_;
  std::map<int, double> evidence_;  // cluster id -> A_c
  std::map<int, double> beside_;    // cluster id -> its evidence beside its slot's MAP walls
  // How the tracks have tested a cluster: the frames it was weighed in with
  // track pairs, and of those, the frames some track moved its evidence.
  struct Tested {
    int weighed = 0;
    int moved = 0;
  };
  std::map<int, Tested> tested_;  // by cluster id
  std::vector<std::vector<int>> extras_;  // the MAP's extra walls per slot (member indices)
  std::vector<Slot> slots_;
  std::vector<int> hidden_;  // cluster ids hidden (as last tested), sorted
  std::vector<int> floor_lines_;  // cluster ids seen through whole (as last tested), sorted
  Refutations refuted_;      // evidence seen through (as last tested), by cluster id
  std::vector<Hypothesis> hypotheses_;
  Psm best_psm_;
  int steps_ = 0;  // frames stepped
};

}  // namespace hallway
