#include "engine/estimator/engine_options.h"

#include <string_view>

#include "engine/aos/aos_options_json.h"

namespace hallway {

bool InputOptions::IsValid(std::string* why) const {
  if (max_width >= 16 && max_width <= 100000) return true;
  if (why) *why = "input.max_width must be in [16, 100000] pixels";
  return false;
}

bool EngineOptions::IsValid(std::string* why) const {
  return input.IsValid(why) && tracker.IsValid(why) && lines.IsValid(why) && boundary.IsValid(why) && boundary_map.IsValid(why) && builder.IsValid(why) &&
         likelihood.IsValid(why) && filter.IsValid(why) && aos.IsValid(why);
}

namespace {

// Every numeric (and yes/no) option once, by section and name: the JSON writer and
// reader both walk this list, so they cannot disagree.
template <typename Options, typename Visit>
void ForEachNumber(Options& o, Visit&& v) {
  v("input", "max_width", o.input.max_width);
  v("tracker", "max_tracks", o.tracker.max_tracks);
  v("tracker", "refill_fraction", o.tracker.refill_fraction);
  v("tracker", "quality_level", o.tracker.quality_level);
  v("tracker", "min_distance_px", o.tracker.min_distance_px);
  v("tracker", "window_px", o.tracker.window_px);
  v("tracker", "pyramid_levels", o.tracker.pyramid_levels);
  v("tracker", "min_eigenvalue", o.tracker.min_eigenvalue);
  v("tracker", "max_forward_backward_px", o.tracker.max_forward_backward_px);
  v("tracker", "history", o.tracker.history);
  v("lines", "min_length_px", o.lines.min_length_px);
  v("lines", "lsd_scale", o.lines.lsd_scale);
  v("lines", "lsd_sigma_scale", o.lines.lsd_sigma_scale);
  v("boundary", "vertical_tolerance", o.boundary.vertical_tolerance);
  v("boundary", "horizon_margin_px", o.boundary.horizon_margin_px);
  v("boundary", "max_range", o.boundary.max_range);
  v("boundary", "min_map_length", o.boundary.min_map_length);
  v("boundary", "border_margin_px", o.boundary.border_margin_px);
  v("boundary", "extend_to_lower_edge", o.boundary.extend_to_lower_edge);
  v("boundary", "side_near_px", o.boundary.side_near_px);
  v("boundary", "side_far_px", o.boundary.side_far_px);
  v("boundary", "alike_contrast", o.boundary.alike_contrast);
  v("boundary", "band_height", o.boundary.band_height);
  v("boundary", "band_turn", o.boundary.band_turn);
  v("boundary_map", "association_angle", o.boundary_map.association_angle);
  v("boundary_map", "association_offset", o.boundary_map.association_offset);
  v("boundary_map", "association_px", o.boundary_map.association_px);
  v("boundary_map", "vertical_join_px", o.boundary_map.vertical_join_px);
  v("boundary_map", "jump_join_px", o.boundary_map.jump_join_px);
  v("boundary_map", "jump_ratio", o.boundary_map.jump_ratio);
  v("boundary_map", "join_gap", o.boundary_map.join_gap);
  v("boundary_map", "merge_angle", o.boundary_map.merge_angle);
  v("boundary_map", "merge_offset", o.boundary_map.merge_offset);
  v("builder", "opening_gap", o.builder.opening_gap);
  v("builder", "min_segment", o.builder.min_segment);
  v("builder", "corner_snap", o.builder.corner_snap);
  v("builder", "min_corner_angle", o.builder.min_corner_angle);
  v("builder", "corner_needs_seen_ends", o.builder.corner_needs_seen_ends);
  v("builder", "end_sighting_tolerance", o.builder.end_sighting_tolerance);
  v("builder", "end_reach", o.builder.end_reach);
  v("builder", "end_agreement", o.builder.end_agreement);
  v("builder", "end_parallax", o.builder.end_parallax);
  v("builder", "end_grazing_floor", o.builder.end_grazing_floor);
  v("builder", "end_grazing_reach", o.builder.end_grazing_reach);
  v("builder", "behind_probe", o.builder.behind_probe);
  v("builder", "behind_margin", o.builder.behind_margin);
  v("builder", "behind_free", o.builder.behind_free);
  v("builder", "occluder_reach", o.builder.occluder_reach);
  v("likelihood", "sigma_px", o.likelihood.sigma_px);
  v("likelihood", "inlier_weight", o.likelihood.inlier_weight);
  v("likelihood", "frame_gap", o.likelihood.frame_gap);
  v("likelihood", "tempering", o.likelihood.tempering);
  v("likelihood", "min_depression", o.likelihood.min_depression);
  v("likelihood", "unmodeled_min_range", o.likelihood.unmodeled_min_range);
  v("filter", "min_cluster_frames", o.filter.min_cluster_frames);
  v("filter", "min_evidence_frames", o.filter.min_evidence_frames);
  v("filter", "pick_from_start", o.filter.pick_from_start);
  v("filter", "min_cluster_length", o.filter.min_cluster_length);
  v("filter", "slot_angle", o.filter.slot_angle);
  v("filter", "slot_offset", o.filter.slot_offset);
  v("filter", "slot_overlap", o.filter.slot_overlap);
  v("filter", "baseboard_gap", o.filter.baseboard_gap);
  v("filter", "borrow_baseboard", o.filter.borrow_baseboard);
  v("filter", "wall_log_prior", o.filter.wall_log_prior);
  v("filter", "foot_log_prior", o.filter.foot_log_prior);
  v("filter", "short_length", o.filter.short_length);
  v("filter", "short_log_prior", o.filter.short_log_prior);
  v("filter", "untested_frames", o.filter.untested_frames);
  v("filter", "untested_log_prior", o.filter.untested_log_prior);
  v("filter", "alike_log_prior", o.filter.alike_log_prior);
  v("filter", "band_top_log_prior", o.filter.band_top_log_prior);
  v("filter", "hidden_fraction", o.filter.hidden_fraction);
  v("filter", "occlusion_margin", o.filter.occlusion_margin);
  v("filter", "seen_through_sightings", o.filter.seen_through_sightings);
  v("filter", "seen_through_margin", o.filter.seen_through_margin);
  v("filter", "seen_through_width", o.filter.seen_through_width);
  v("filter", "seen_through_fraction", o.filter.seen_through_fraction);
  v("filter", "seen_through_keep_evidence", o.filter.seen_through_keep_evidence);
  v("filter", "floor_lines", o.filter.floor_lines);
  v("filter", "floor_line_evidence", o.filter.floor_line_evidence);
  v("filter", "floor_line_margin", o.filter.floor_line_margin);
  v("filter", "floor_line_width", o.filter.floor_line_width);
  v("filter", "context_radius", o.filter.context_radius);
  v("filter", "extra_walls", o.filter.extra_walls);
  v("filter", "extra_min_evidence", o.filter.extra_min_evidence);
  v("filter", "equivalent_sigmas", o.filter.equivalent_sigmas);
  v("filter", "equivalent_precision", o.filter.equivalent_precision);
  v("filter", "equivalent_margin", o.filter.equivalent_margin);
  v("filter", "reported_hypotheses", o.filter.reported_hypotheses);
  kAosOptionFields(o.aos, [&](const char* key, auto& value) { v("aos", key, value); });
}

}  // namespace

Json ToJson(const EngineOptions& options) {
  Json j = Json::object();
  EngineOptions copy = options;
  ForEachNumber(copy, [&](const char* section, const char* key, auto& value) { j[section][key] = value; });
  j["lines"]["detector"] = ToString(options.lines.detector);
  return j;
}

EngineOptions EngineOptionsFromJson(const JsonReader& reader, EngineOptions options) {
  // Unknown sections and keys are refused: a typo must not pass silently.
  const Json defaults = ToJson(options);
  for (const auto& [section, value] : reader.value().items()) {
    if (!defaults.contains(section)) reader.At(section).Fail("unknown section (sections: input, tracker, lines, boundary, boundary_map, builder, likelihood, filter, aos)");
    for (const auto& [key, v] : value.items())
      if (!defaults[section].contains(key)) reader.At(section).At(key).Fail("unknown option");
  }
  ForEachNumber(options, [&](const char* section, const char* key, auto& value) {
    const auto s = reader.Find(section);
    if (!s) return;
    const auto k = s->Find(key);
    if (!k) return;
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, bool>)
      value = k->Bool();
    else if constexpr (std::is_same_v<std::decay_t<decltype(value)>, int>)
      value = static_cast<int>(k->Int());
    else
      value = k->Number();
  });
  if (const auto lines = reader.Find("lines"))
    if (const auto d = lines->Find("detector")) {
      const std::string name = d->String();
      if (name == "lsd")
        options.lines.detector = LineDetector::kLsd;
      else if (name == "fld")
        options.lines.detector = LineDetector::kFld;
      else
        d->Fail("must be lsd or fld (got \"" + name + "\")");
    }
  std::string why;
  if (!options.IsValid(&why)) reader.Fail(why);
  return options;
}

}  // namespace hallway
