#pragma once
// RenderOptions as JSON: {"threads": 0, "supersampling": 1}.

#include "engine/core/json_reader.h"
#include "renderer/renderer.h"

namespace hallway {

Json ToJson(const RenderOptions& options);
// Options left out keep their value in `defaults`; unknown keys, wrong
// types and invalid values are refused with an InputError naming the field.
RenderOptions RenderOptionsFromJson(const JsonReader& reader, RenderOptions defaults = {});

}  // namespace hallway
