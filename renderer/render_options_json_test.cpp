#include <gtest/gtest.h>

#include "renderer/render_options_json.h"
#include "tests/testing/options_json_testing.h"

namespace hallway {
namespace {

TEST(OptionsJson, Render) { testing::ExpectOptionsJsonLaws<RenderOptions>(RenderOptionsFromJson); }

}  // namespace
}  // namespace hallway
