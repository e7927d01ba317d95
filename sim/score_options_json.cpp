#include "sim/score_options_json.h"

#include "engine/core/option_fields.h"

namespace hallway {
namespace {

constexpr auto kScoreFields = [](auto& o, auto&& field) {
  field("angle_tolerance", o.angle_tolerance);
  field("offset_tolerance", o.offset_tolerance);
  field("endpoint_tolerance", o.endpoint_tolerance);
  field("psi_tolerance", o.psi_tolerance);
  field("psi_tie", o.psi_tie);
};

}  // namespace

Json ToJson(const ScoreOptions& options) { return FieldsToJson(options, kScoreFields); }
ScoreOptions ScoreOptionsFromJson(const JsonReader& reader, ScoreOptions defaults) { return ValidFieldsFromJson(reader, defaults, kScoreFields); }

}  // namespace hallway
