#include <gtest/gtest.h>

#include "tests/testing/options_json_testing.h"
#include "worlds/world_options_json.h"

namespace hallway {
namespace {

TEST(OptionsJson, Layout) { testing::ExpectOptionsJsonLaws<LayoutOptions>(LayoutOptionsFromJson); }
TEST(OptionsJson, FloorPlan) { testing::ExpectOptionsJsonLaws<FloorPlanOptions>(FloorPlanOptionsFromJson); }
TEST(OptionsJson, Truth) { testing::ExpectOptionsJsonLaws<TruthOptions>(TruthOptionsFromJson); }

}  // namespace
}  // namespace hallway
