#include "engine/estimator/estimate_json.h"

#include "engine/model/model_json.h"

namespace hallway {

Json TimesToJson(const StageTimes& t) {
  return {{"tracking", t.tracking_ms}, {"lines", t.lines_ms}, {"boundaries", t.boundaries_ms}, {"filter", t.filter_ms}, {"aos", t.aos_ms},
          {"total", t.total_ms()}};
}

Json ToJson(const Estimate& e) {
  Json j;
  j["schema"] = kEstimateSchema;
  j["frame"] = e.frame;
  j["t"] = e.t;
  j["state"] = ToString(e.state);
  j["message"] = e.message;
  j["psm"] = ToJson(e.psm);
  j["aos"] = ToJson(e.aos);
  Json top = Json::array();
  for (const HypothesisSummary& h : e.top)
    top.push_back({{"flipped_cluster", h.flipped_cluster}, {"log_posterior", h.log_posterior}, {"probability", h.probability}, {"walls", h.walls}});
  j["posterior"] = {{"slots", e.slots}, {"alternatives", e.alternatives}, {"hypotheses", e.hypotheses}, {"map_probability", e.map_probability},
                    {"top", top}, {"hypothesis_set", ToJson(e.hypothesis_set)}};
  j["features"] = {{"tracks", e.tracks}, {"segments", e.segments}, {"boundary_candidates", e.boundary_candidates}, {"clusters", e.clusters}};
  return j;
}

EstimateModels EstimateModelsFromJson(const JsonReader& r) {
  r.ExpectSchema(kEstimateSchema);
  EstimateModels m;
  m.frame = static_cast<int>(r.At("frame").Int());
  m.psm = PsmFromJson(r.At("psm"));
  m.aos = AosFromJson(r.At("aos"));
  if (const auto p = r.Find("posterior"))
    if (const auto set = p->Find("hypothesis_set")) m.hypothesis_set = PsmFromJson(*set);
  return m;
}

EstimateModels ReadEstimateFile(const std::filesystem::path& file) {
  const Json j = ReadJsonFile(file);
  return WithFileContext(file, [&] { return EstimateModelsFromJson(JsonReader(j, "")); });
}

}  // namespace hallway
