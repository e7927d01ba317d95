#pragma once
// The "hallway.world/1" JSON form of a WorldSpec (docs/formats.md).
// Unknown keys, wrong types, NaN and out-of-range values are rejected with
// an InputError naming the field.

#include <filesystem>

#include "engine/core/json_reader.h"
#include "worlds/world.h"

namespace hallway {

inline constexpr std::string_view kWorldSchema = "hallway.world/1";

Json ToJson(const WorldSpec& spec);
WorldSpec WorldSpecFromJson(const JsonReader& reader);
WorldSpec ReadWorldSpecFile(const std::filesystem::path& file);

}  // namespace hallway
