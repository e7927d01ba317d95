#include "engine/hypotheses/alternative_cache.h"

namespace hallway {

AlternativeCache::AlternativeCache(const BoundaryMap& map, const PsmBuilderOptions& builder, const PinholeIntrinsics& K,
                                   const TrackPairs& pairs, const LikelihoodOptions& likelihood, const Refutations& refuted)
    : map_(map), builder_(builder), pairs_(pairs), scorer_(K, pairs, likelihood), refuted_(refuted) {}

AlternativeCache::Entry& AlternativeCache::Get(const std::vector<int>& walls) {
  auto it = entries_.find(walls);
  if (it == entries_.end()) it = entries_.emplace(walls, Entry(BuildPsm(map_, walls, builder_, refuted_))).first;
  return it->second;
}

double AlternativeCache::LogLikelihood(const std::vector<int>& walls, const std::vector<std::size_t>& indices) {
  Entry& e = Get(walls);
  if (e.scores.empty()) e.scores.resize(pairs_.pairs.size());
  double sum = 0;
  for (std::size_t i : indices) {
    if (!e.scores[i]) e.scores[i] = scorer_.LogLikelihood(e.caster, pairs_.pairs[i]);
    sum += *e.scores[i];
  }
  return sum;
}

}  // namespace hallway
