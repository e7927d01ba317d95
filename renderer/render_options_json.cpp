#include "renderer/render_options_json.h"

#include "engine/core/option_fields.h"

namespace hallway {
namespace {

constexpr auto kRenderFields = [](auto& o, auto&& field) {
  field("threads", o.threads);
  field("supersampling", o.supersampling);
};

}  // namespace

Json ToJson(const RenderOptions& options) { return FieldsToJson(options, kRenderFields); }

RenderOptions RenderOptionsFromJson(const JsonReader& reader, RenderOptions defaults) { return ValidFieldsFromJson(reader, defaults, kRenderFields); }

}  // namespace hallway
