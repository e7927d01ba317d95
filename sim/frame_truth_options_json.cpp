#include "sim/frame_truth_options_json.h"

#include "engine/aos/aos_options_json.h"
#include "engine/core/option_fields.h"

namespace hallway {
namespace {

constexpr auto kVisibilityFields = [](auto& o, auto&& field) {
  field("max_range", o.max_range);
  field("bisection_steps", o.bisection_steps);
};

constexpr auto kKnowledgeFields = [](auto& o, auto&& field) {
  field("endpoint_snap", o.endpoint_snap);
  field("merge_gap", o.merge_gap);
  field("min_length", o.min_length);
};

constexpr auto kRegionFields = [](auto& o, auto&& field) {
  field("margin", o.margin);
  field("arc_points", o.arc_points);
  field("circle_points", o.circle_points);
};

}  // namespace

Json ToJson(const VisibilityOptions& options) { return FieldsToJson(options, kVisibilityFields); }
VisibilityOptions VisibilityOptionsFromJson(const JsonReader& reader, VisibilityOptions defaults) {
  return ValidFieldsFromJson(reader, defaults, kVisibilityFields);
}

Json ToJson(const KnowledgeOptions& options) { return FieldsToJson(options, kKnowledgeFields); }
KnowledgeOptions KnowledgeOptionsFromJson(const JsonReader& reader, KnowledgeOptions defaults) {
  return ValidFieldsFromJson(reader, defaults, kKnowledgeFields);
}

Json ToJson(const RegionOptions& options) { return FieldsToJson(options, kRegionFields); }
RegionOptions RegionOptionsFromJson(const JsonReader& reader, RegionOptions defaults) { return ValidFieldsFromJson(reader, defaults, kRegionFields); }

Json ToJson(const FrameTruthOptions& o) {
  return {{"visibility", ToJson(o.visibility)}, {"knowledge", ToJson(o.knowledge)}, {"region", ToJson(o.region)}, {"aos", ToJson(o.aos)}};
}

FrameTruthOptions FrameTruthOptionsFromJson(const JsonReader& reader, FrameTruthOptions o) {
  reader.AllowOnly({"visibility", "knowledge", "region", "aos"});
  if (auto v = reader.Find("visibility")) o.visibility = VisibilityOptionsFromJson(*v, o.visibility);
  if (auto v = reader.Find("knowledge")) o.knowledge = KnowledgeOptionsFromJson(*v, o.knowledge);
  if (auto v = reader.Find("region")) o.region = RegionOptionsFromJson(*v, o.region);
  if (auto v = reader.Find("aos")) o.aos = AosOptionsFromJson(*v, o.aos);
  std::string why;
  if (!o.IsValid(&why)) reader.Fail(why);
  return o;
}

}  // namespace hallway
