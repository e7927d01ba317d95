#include "engine/estimator/engine_options.h"

namespace hallway {

bool EngineOptions::IsValid(std::string* why) const {
  return tracker.IsValid(why) && lines.IsValid(why) && boundary.IsValid(why) && boundary_map.IsValid(why) && builder.IsValid(why) &&
         likelihood.IsValid(why) && filter.IsValid(why) && aos.IsValid(why);
}

Json ToJson(const EngineOptions& o) {
  Json j;
  j["tracker"] = {{"max_tracks", o.tracker.max_tracks},
                  {"refill_fraction", o.tracker.refill_fraction},
                  {"quality_level", o.tracker.quality_level},
                  {"min_distance_px", o.tracker.min_distance_px},
                  {"window_px", o.tracker.window_px},
                  {"pyramid_levels", o.tracker.pyramid_levels},
                  {"max_forward_backward_px", o.tracker.max_forward_backward_px},
                  {"history", o.tracker.history}};
  j["lines"] = {{"detector", ToString(o.lines.detector)}, {"min_length_px", o.lines.min_length_px}};
  j["boundary"] = {{"vertical_tolerance", o.boundary.vertical_tolerance},
                   {"horizon_margin_px", o.boundary.horizon_margin_px},
                   {"max_range", o.boundary.max_range},
                   {"min_map_length", o.boundary.min_map_length},
                   {"border_margin_px", o.boundary.border_margin_px}};
  j["boundary_map"] = {{"association_angle", o.boundary_map.association_angle},
                       {"association_offset", o.boundary_map.association_offset},
                       {"offset_per_metre", o.boundary_map.offset_per_metre},
                       {"join_gap", o.boundary_map.join_gap},
                       {"merge_angle", o.boundary_map.merge_angle},
                       {"merge_offset", o.boundary_map.merge_offset}};
  j["builder"] = {{"opening_gap", o.builder.opening_gap},
                  {"min_segment", o.builder.min_segment},
                  {"corner_snap", o.builder.corner_snap},
                  {"min_corner_angle", o.builder.min_corner_angle},
                  {"end_sighting_tolerance", o.builder.end_sighting_tolerance},
                  {"behind_probe", o.builder.behind_probe},
                  {"behind_margin", o.builder.behind_margin}};
  j["likelihood"] = {{"sigma_px", o.likelihood.sigma_px},
                     {"inlier_weight", o.likelihood.inlier_weight},
                     {"frame_gap", o.likelihood.frame_gap},
                     {"tempering", o.likelihood.tempering}};
  j["filter"] = {{"min_cluster_frames", o.filter.min_cluster_frames},
                 {"min_cluster_length", o.filter.min_cluster_length},
                 {"slot_angle", o.filter.slot_angle},
                 {"slot_offset", o.filter.slot_offset},
                 {"slot_overlap", o.filter.slot_overlap},
                 {"baseboard_gap", o.filter.baseboard_gap},
                 {"wall_log_prior", o.filter.wall_log_prior},
                 {"foot_log_prior", o.filter.foot_log_prior},
                 {"hidden_fraction", o.filter.hidden_fraction},
                 {"occlusion_margin", o.filter.occlusion_margin},
                 {"reported_hypotheses", o.filter.reported_hypotheses}};
  j["aos"] = {{"field_radius", o.aos.field_radius},
              {"robot_width", o.aos.robot_width},
              {"similar_gateway_angle", o.aos.similar_gateway_angle},
              {"similar_gateway_offset", o.aos.similar_gateway_offset},
              {"exit_scan_step", o.aos.exit_scan_step},
              {"min_exit_arc", o.aos.min_exit_arc},
              {"path_similarity_threshold", o.aos.path_similarity_threshold},
              {"perpendicular_tolerance", o.aos.perpendicular_tolerance},
              {"max_gateway_length", o.aos.max_gateway_length},
              {"corner_tolerance", o.aos.corner_tolerance},
              {"epsilon", o.aos.epsilon}};
  return j;
}

}  // namespace hallway
