#include "engine/core/error.h"

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "engine/core/json_reader.h"

namespace hallway {
namespace {

namespace fs = std::filesystem;

TEST(CoreError, InputErrorCarriesWhereAndWhy) {
  const InputError e("--field-radius", "must be > 0");
  EXPECT_STREQ(e.what(), "--field-radius: must be > 0");
  EXPECT_EQ(e.where(), "--field-radius");
  EXPECT_EQ(e.why(), "must be > 0");
  EXPECT_STREQ(InputError("", "no place").what(), "no place");
}

TEST(CoreError, FormatNumberIsShortWithSixDigits) {
  EXPECT_EQ(FormatNumber(-1), "-1");
  EXPECT_EQ(FormatNumber(0.25), "0.25");
  EXPECT_EQ(FormatNumber(1e-6), "1e-06");
  EXPECT_EQ(FormatNumber(13.107234), "13.1072");
}

// A path under a regular file: nothing can be created there, even by root.
class CoreOutputError : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hallway_error_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "a_file") << "x";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CoreOutputError, AFolderThatCannotBeCreatedNamesItselfAndTheReason) {
  const fs::path bad = dir_ / "a_file" / "sub";
  try {
    CreateDirectories(bad);
    FAIL() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_NE(std::string(e.what()).find(bad.string() + ": cannot create the folder: "), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CreateDirectories(dir_ / "ok" / "deeper"));
  EXPECT_THROW(CreateDirectories(dir_ / "a_file"), OutputError);  // a file of that name
}

TEST_F(CoreOutputError, AJsonFileThatCannotBeWrittenIsAnOutputErrorNotBadInput) {
  const fs::path bad = dir_ / "a_file" / "doc.json";
  try {
    WriteJsonFile(bad, Json{{"a", 1}});
    FAIL() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_NE(std::string(e.what()).find("cannot write: "), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hallway
