#pragma once
// The PSMs of one filter step's alternatives, each built once, with each
// track pair scored under each at most once.
//
// The filter's coordinate-wise update asks for the same wall sets over and
// over within a frame: the MAP in every slot's comparison, and a slot's "no
// wall" context in both its hidden test and its weighing. The cache builds
// each distinct set's PSM (BuildPsm) and ray caster on first use, and keeps
// each pair's log-likelihood under it (TrackScorer), so a sum over any
// subset of the pairs costs only the pairs not yet scored. Sums run over
// the given indices in their order: the same numbers as scoring afresh.

#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "engine/geometry/psm_ray_caster.h"
#include "engine/hypotheses/boundary_map.h"
#include "engine/hypotheses/psm_builder.h"
#include "engine/hypotheses/track_likelihood.h"

namespace hallway {

class AlternativeCache {
 public:
  // `map`, `pairs` and `refuted` must outlive the cache (one filter step),
  // and `refuted` must not change once a PSM is built.
  AlternativeCache(const BoundaryMap& map, const PsmBuilderOptions& builder, const PinholeIntrinsics& K, const TrackPairs& pairs,
                   const LikelihoodOptions& likelihood, const Refutations& refuted);

  // BuildPsm(map, walls, builder, refuted) (walls: cluster ids, sorted) and its caster.
  const Psm& PsmOf(const std::vector<int>& walls) { return Get(walls).psm; }
  const PsmRayCaster& CasterOf(const std::vector<int>& walls) { return Get(walls).caster; }
  // The summed log-likelihood under BuildPsm(map, walls) of pairs.pairs[i]
  // for i in `indices` (before tempering).
  double LogLikelihood(const std::vector<int>& walls, const std::vector<std::size_t>& indices);
  // Distinct wall sets built so far.
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    explicit Entry(Psm p) : psm(std::move(p)), caster(psm) {}
    Psm psm;
    PsmRayCaster caster;
    std::vector<std::optional<double>> scores;  // per pair, once scored
  };
  Entry& Get(const std::vector<int>& walls);

  const BoundaryMap& map_;
  PsmBuilderOptions builder_;
  const TrackPairs& pairs_;
  TrackScorer scorer_;
  const Refutations& refuted_;
  std::map<std::vector<int>, Entry> entries_;
};

}  // namespace hallway
