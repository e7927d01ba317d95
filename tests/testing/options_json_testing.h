#pragma once
// The laws every options struct's JSON keeps (header-only, for the tests
// beside each struct): the defaults and a value with every field changed
// survive ToJson -> FromJson (operator==), reading gives back the very
// document, and an unknown key or a wrong type is refused naming the field.
//
//   ExpectOptionsJsonLaws<TrajectoryOptions>(TrajectoryOptionsFromJson);

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/core/error.h"
#include "engine/core/json_reader.h"

namespace hallway::testing {

// Every number of `j` moved a little (0 -> 0.001 or 1, x -> 1.01 x or x + 1)
// and every bool flipped, recursively; strings are kept.
inline Json ChangeEveryField(const Json& j) {
  if (j.is_object()) {
    Json out = Json::object();
    for (const auto& [k, v] : j.items()) out[k] = k == "schema" ? v : ChangeEveryField(v);
    return out;
  }
  if (j.is_array()) {
    Json out = Json::array();
    for (const Json& v : j) out.push_back(ChangeEveryField(v));
    return out;
  }
  if (j.is_boolean()) return !j.get<bool>();
  if (j.is_number_integer() || j.is_number_unsigned()) return j.get<std::int64_t>() + 1;
  if (j.is_number_float()) {
    const double x = j.get<double>();
    return x == 0.0 ? 0.001 : 1.01 * x;
  }
  return j;
}

template <typename T, typename FromJson>
void ExpectOptionsJsonLaws(FromJson&& from_json, const T& defaults = T{}) {
  const Json d = ToJson(defaults);
  EXPECT_TRUE(from_json(JsonReader(d, "options"), T{}) == defaults) << d.dump();
  EXPECT_EQ(ToJson(from_json(JsonReader(Json::object(), "options"), defaults)), d) << "an empty document keeps the defaults";
  // Every field changed: read back whole, and different from the defaults.
  const Json changed = ChangeEveryField(d);
  const T c = from_json(JsonReader(changed, "options"), T{});
  EXPECT_EQ(ToJson(c), changed);
  EXPECT_FALSE(c == defaults);
  const Json again = ToJson(c);
  EXPECT_TRUE(from_json(JsonReader(again, "options"), T{}) == c);
  // Each field alone: read, it changes the struct (the list names a member).
  for (const auto& [key, value] : d.items()) {
    if (!value.is_primitive()) continue;
    Json one = d;
    one[key] = changed[key];
    EXPECT_FALSE(from_json(JsonReader(one, "options"), T{}) == defaults) << key;
    Json wrong = d;
    wrong[key] = value.is_string() ? Json(1) : Json("text");
    try {
      (void)from_json(JsonReader(wrong, "options"), T{});
      ADD_FAILURE() << "accepted a wrong type for " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("options." + key), std::string::npos) << e.what();
    }
  }
  Json unknown = d;
  unknown["no_such_option"] = 1;
  try {
    (void)from_json(JsonReader(unknown, "options"), T{});
    ADD_FAILURE() << "accepted an unknown option";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_option"), std::string::npos) << e.what();
  }
}

}  // namespace hallway::testing
