#pragma once
// JSON forms of the model types (see docs/formats.md):
//   Psm: {"schema": "hallway.psm/1", "walls": [{"id", "alpha", "d",
//         "normal": [nx, ny] (optional on input, checked when present),
//         "segments": [[E, E], ...]}]},  E = {"x", "y", "type"}
//   Aos: {"schema": "hallway.aos/1", "at_place", "paths", "opportunities":
//         [{"path", "direction": "+"|"-", "type", "gateway": {"p1": [x, y],
//         "p2": [x, y] | null, "psi"}}]}
// Readers reject unknown fields, wrong types and invalid models with an
// InputError naming the field.

#include "engine/core/json_reader.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway {

inline constexpr std::string_view kPsmSchema = "hallway.psm/1";
inline constexpr std::string_view kAosSchema = "hallway.aos/1";

Json ToJson(const Psm& psm);
Json ToJson(const Aos& aos);

// Parses and validates (ValidatePsm); `reader` names the document.
Psm PsmFromJson(const JsonReader& reader);
Aos AosFromJson(const JsonReader& reader);

// File helpers: errors are prefixed by the file name.
Psm ReadPsmFile(const std::filesystem::path& file);
void WritePsmFile(const std::filesystem::path& file, const Psm& psm);

}  // namespace hallway
