#include "engine/aos/aos_options_json.h"

#include "engine/core/option_fields.h"

namespace hallway {

Json ToJson(const AosOptions& options) { return FieldsToJson(options, kAosOptionFields); }

AosOptions AosOptionsFromJson(const JsonReader& reader, AosOptions defaults) { return ValidFieldsFromJson(reader, defaults, kAosOptionFields); }

}  // namespace hallway
