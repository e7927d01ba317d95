#pragma once
// Options structs written to and read from JSON through one list of their
// fields, so that the writer and the reader cannot disagree and a field
// added to the list travels whole (manifests, run summaries, sweep files).
//
// A struct's list is a callable that hands each scalar member to a visitor:
//
//   constexpr auto kTrajectoryFields = [](auto& o, auto&& field) {
//     field("fps", o.fps);
//     field("max_frames", o.max_frames);
//   };
//   Json j = FieldsToJson(options, kTrajectoryFields);            // every field
//   FieldsFromJson(JsonReader(j, "trajectory"), options, kTrajectoryFields);
//
// Members may be double, int, bool, std::uint64_t or std::string. Reading
// keeps the value of every field the document leaves out and refuses
// unknown keys and wrong types with an InputError naming the field;
// ValidFieldsFromJson then refuses an invalid result (IsValid's reason).

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/core/json_reader.h"

namespace hallway {

template <typename T, typename List>
Json FieldsToJson(const T& options, List&& list) {
  Json j = Json::object();
  T copy = options;  // the list takes non-const members
  list(copy, [&](const char* key, auto& value) { j[key] = value; });
  return j;
}

template <typename T, typename List>
void FieldsFromJson(const JsonReader& reader, T& options, List&& list) {
  if (!reader.value().is_object()) reader.Fail("must be an object");
  std::vector<std::string_view> keys;
  list(options, [&](const char* key, auto&) { keys.push_back(key); });
  for (const auto& [key, value] : reader.value().items()) {
    bool known = false;
    for (std::string_view k : keys) known = known || k == key;
    if (!known) reader.At(key).Fail("unknown option");
  }
  list(options, [&](const char* key, auto& value) {
    const std::optional<JsonReader> v = reader.Find(key);
    if (!v) return;
    using V = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<V, bool>) {
      value = v->Bool();
    } else if constexpr (std::is_same_v<V, int>) {
      value = v->Int32();
    } else if constexpr (std::is_same_v<V, std::uint64_t>) {
      value = v->UInt();
    } else if constexpr (std::is_same_v<V, std::string>) {
      value = v->String();
    } else {
      static_assert(std::is_same_v<V, double>, "option fields are double, int, bool, std::uint64_t or std::string");
      value = v->Number();
    }
  });
}

// FieldsFromJson into a copy of `defaults`, then T::IsValid.
template <typename T, typename List>
T ValidFieldsFromJson(const JsonReader& reader, T defaults, List&& list) {
  FieldsFromJson(reader, defaults, list);
  std::string why;
  if (!defaults.IsValid(&why)) reader.Fail(why);
  return defaults;
}

}  // namespace hallway
