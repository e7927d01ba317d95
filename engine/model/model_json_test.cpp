#include "engine/model/model_json.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "tests/testing/model_checks.h"

namespace hallway {
namespace {

Psm SideOpening() {
  // A corridor along +x with an opening in its north wall between x = 4 and 6.
  Psm psm;
  psm.walls.push_back(MakeWall(0, {{{{10, 0}, EndpointType::kDihedral}, {{0, 0}, EndpointType::kDihedral}}}));
  psm.walls.push_back(MakeWall(1, {{{{0, 2}, EndpointType::kDihedral}, {{4, 2}, EndpointType::kOccluding}},
                                   {{{6, 2}, EndpointType::kOccluding}, {{10, 2}, EndpointType::kIndefinite}}}));
  return psm;
}

std::string ErrorOf(const Json& j) {
  try {
    PsmFromJson(JsonReader(j, ""));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelJson, PsmRoundTripIsExact) {
  const Psm psm = SideOpening();
  const Json j = ToJson(psm);
  EXPECT_EQ(j["schema"], "hallway.psm/1");
  const Psm back = PsmFromJson(JsonReader(j, ""));
  testing::ExpectPsmNear(back, psm, 0.0);
  EXPECT_EQ(DumpJson(ToJson(back)), DumpJson(j));
}

TEST(ModelJson, PsmErrorsNameTheField) {
  Json j = ToJson(SideOpening());
  j["walls"][1]["segments"][0][1]["type"] = "corner";
  EXPECT_EQ(ErrorOf(j), "walls[1].segments[0][1].type: must be one of dihedral, occluding, indefinite (got \"corner\")");

  j = ToJson(SideOpening());
  j["walls"][0]["colour"] = "red";
  EXPECT_EQ(ErrorOf(j).rfind("walls[0].colour: unknown field", 0), 0u) << ErrorOf(j);

  j = ToJson(SideOpening());
  j["walls"][0].erase("d");
  EXPECT_EQ(ErrorOf(j), "walls[0].d: required field is missing");

  j = ToJson(SideOpening());
  j["walls"][0]["normal"] = Json::array({0.0, 2.0});
  EXPECT_EQ(ErrorOf(j).rfind("walls[0].normal: must be a unit vector", 0), 0u) << ErrorOf(j);

  j = ToJson(SideOpening());
  j["walls"][1]["segments"][1][0]["x"] = 3.0;  // overlaps segment 0
  EXPECT_NE(ErrorOf(j).find("walls[1].segments[1]: overlaps"), std::string::npos) << ErrorOf(j);

  j = ToJson(SideOpening());
  j["schema"] = "hallway.psm/0";
  EXPECT_EQ(ErrorOf(j), "schema: must be \"hallway.psm/1\" (got \"hallway.psm/0\")");

  j = ToJson(SideOpening());
  j["walls"][0]["alpha"] = "up";
  EXPECT_EQ(ErrorOf(j), "walls[0].alpha: must be a number (got a string)");
}

TEST(ModelJson, AosRoundTrip) {
  Aos aos;
  aos.paths = 2;
  aos.opportunities.push_back({0, PathDirection::kPlus, OpportunityType::kObserved, {{1, 2}, Vec2(3, 2), 1.5}});
  aos.opportunities.push_back({1, PathDirection::kPlus, OpportunityType::kPartiallyObserved, {{0, 0}, std::nullopt, 3.0}});
  aos.opportunities.push_back({0, PathDirection::kMinus, OpportunityType::kObserved, {{1, 0}, Vec2(3, 0), -1.5}});
  aos.opportunities.push_back({1, PathDirection::kMinus, OpportunityType::kUnnavigable, {{0, 1}, Vec2(0, 2), 0.0}});
  const Json j = ToJson(aos);
  EXPECT_EQ(j["schema"], "hallway.aos/1");
  EXPECT_TRUE(j["at_place"].get<bool>());
  EXPECT_TRUE(j["opportunities"][1]["gateway"]["p2"].is_null());
  const Aos back = AosFromJson(JsonReader(j, ""));
  EXPECT_EQ(DumpJson(ToJson(back)), DumpJson(j));
}

TEST(ModelJson, AosRejectsBadFields) {
  Aos aos;
  aos.paths = 1;
  aos.opportunities.push_back({0, PathDirection::kPlus, OpportunityType::kExiting, {{1, 2}, Vec2(3, 2), 0.0}});
  Json j = ToJson(aos);
  j["opportunities"][0]["direction"] = "up";
  try {
    AosFromJson(JsonReader(j, ""));
    FAIL() << "accepted a bad direction";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "opportunities[0].direction: must be \"+\" or \"-\" (got \"up\")");
  }
  j = ToJson(aos);
  j["opportunities"][0]["path"] = 3;
  EXPECT_THROW(AosFromJson(JsonReader(j, "")), InputError);
}

TEST(ModelAos, PlaceOrPath) {
  Aos corridor;
  corridor.paths = 1;
  corridor.opportunities = {{0, PathDirection::kPlus, OpportunityType::kExiting, {}},
                            {0, PathDirection::kMinus, OpportunityType::kExiting, {}}};
  EXPECT_FALSE(corridor.AtPlace());
  Aos dead_end = corridor;
  dead_end.opportunities[1].type = OpportunityType::kUnnavigable;
  EXPECT_TRUE(dead_end.AtPlace());
  Aos two_paths = corridor;
  two_paths.paths = 2;
  two_paths.opportunities[1].path = 1;
  EXPECT_TRUE(two_paths.AtPlace());
}

}  // namespace
}  // namespace hallway
