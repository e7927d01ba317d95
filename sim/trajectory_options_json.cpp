#include "sim/trajectory_options_json.h"

#include "engine/core/option_fields.h"

namespace hallway {
namespace {

constexpr auto kTrajectoryFields = [](auto& o, auto&& field) {
  field("fps", o.fps);
  field("speed", o.speed);
  field("turn_rate", o.turn_rate);
  field("acceleration", o.acceleration);
  field("turn_radius", o.turn_radius);
  field("end_clearance", o.end_clearance);
  field("margin", o.margin);
  field("max_frames", o.max_frames);
};

}  // namespace

Json ToJson(const TrajectoryOptions& options) { return FieldsToJson(options, kTrajectoryFields); }

TrajectoryOptions TrajectoryOptionsFromJson(const JsonReader& reader, TrajectoryOptions defaults) {
  return ValidFieldsFromJson(reader, defaults, kTrajectoryFields);
}

}  // namespace hallway
