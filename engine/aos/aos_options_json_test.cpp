#include <gtest/gtest.h>

#include "engine/aos/aos_options_json.h"
#include "tests/testing/options_json_testing.h"

namespace hallway {
namespace {

TEST(OptionsJson, Aos) {
  testing::ExpectOptionsJsonLaws<AosOptions>(AosOptionsFromJson);
  EXPECT_EQ(ToJson(AosOptions{}).size(), 16u);  // every field of AosOptions
}

}  // namespace
}  // namespace hallway
