// Strict input and whole-file output (issue 15): values echoed in messages
// stay on one line and short; JSON with duplicate keys, trailing bytes or
// numbers beyond a double is bad input; integers are range-checked; numbers
// typed by people are read exactly; a failed write leaves no file.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/core/error.h"
#include "engine/core/file_write.h"
#include "engine/core/json_reader.h"
#include "engine/core/number_text.h"

namespace hallway {
namespace {

namespace fs = std::filesystem;

std::string ParseError(std::string_view text) {
  try {
    ParseJson(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CoreStrictInput, QuotedEscapesAndShortens) {
  EXPECT_EQ(Quoted("abc"), "\"abc\"");
  EXPECT_EQ(Quoted("a\nb\"c\\"), "\"a\\nb\\\"c\\\\\"");
  EXPECT_EQ(Quoted(std::string("a\0b", 3)), "\"a\\x00b\"");
  const std::string big(10'000'000, 'x');
  const std::string q = Quoted(big);
  EXPECT_LT(q.size(), 100u);
  EXPECT_NE(q.find("... (10000000 bytes)"), std::string::npos) << q;
  EXPECT_EQ(OneLine("line one\nline two\r"), "line one\\nline two\\r");
}

TEST(CoreStrictInput, JsonDuplicateKeysTrailingBytesAndOverflowAreRefused) {
  EXPECT_EQ(ParseError(R"({"a": 1, "b": {"c": [1, {"d": 2}]}})"), "");
  EXPECT_EQ(ParseError(R"({"width": -5, "width": 2.67})"), "f.json: width: duplicate key (each key may appear once in an object)");
  EXPECT_EQ(ParseError(R"({"e": [{"a": 1}, {"a": 1, "a": 2}]})"), "f.json: e[1].a: duplicate key (each key may appear once in an object)");
  EXPECT_EQ(ParseError(R"({"a": {"x": 1}, "b": {"x": 1}})"), "") << "the same key in two objects is fine";
  EXPECT_NE(ParseError("{} x").find("f.json: invalid JSON"), std::string::npos);
  EXPECT_NE(ParseError(std::string("{}\0", 3)).find("f.json: invalid JSON"), std::string::npos);
  EXPECT_NE(ParseError(R"({"h": 1e309})").find("f.json: invalid JSON"), std::string::npos) << ParseError(R"({"h": 1e309})");
  const std::string e = ParseError("{\"a\nb\": 1, \"a\nb\": 2}");
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

// A fuzz finding: the path of a value nested 2,000 deep was echoed whole
// (one 4 kB line); it is shown by its start and end.
TEST(CoreStrictInput, DeepPathsAreShortened) {
  Json j = "not a number";
  for (int i = 0; i < 2000; ++i) j = Json::array({j});
  JsonReader r(j, "file.json");
  for (int i = 0; i < 2000; ++i) r = r.At(std::size_t{0});
  try {
    r.Number();
    FAIL() << "a string is no number";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_LT(m.size(), 300u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
    EXPECT_EQ(m.rfind("file.json[0]", 0), 0u) << m;
    EXPECT_NE(m.find("..."), std::string::npos);
  }
}

TEST(CoreStrictInput, IntegersAreRangeChecked) {
  const Json doc = ParseJson(R"({"id": 4294967296, "n": -1, "big": 18446744073709551615, "ok": 7})", "f");
  const JsonReader r(doc, "");
  EXPECT_EQ(r.At("ok").Int32(), 7);
  const auto error = [&](auto f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error([&] { r.At("id").Int32(); }), "id: must be an integer in [-2147483648, 2147483647] (got 4294967296)");
  EXPECT_EQ(error([&] { r.At("n").Int32In(0, 10); }), "n: must be an integer in [0, 10] (got -1)");
  EXPECT_EQ(error([&] { r.At("big").Int(); }), "big: must be an integer that fits 64 bits (got 18446744073709551615)");
  EXPECT_EQ(r.At("big").UInt(), 18446744073709551615ull);
}

TEST(CoreStrictInput, NumbersTypedByPeopleAreReadExactly) {
  EXPECT_EQ(ParseFiniteDouble("1.5"), 1.5);
  EXPECT_EQ(ParseFiniteDouble("-2e-3"), -2e-3);
  EXPECT_EQ(ParseFiniteDouble(".5"), 0.5);
  for (const char* bad : {"", " 1", "1 ", "0x10", "1e309", "inf", "nan", "1,", "+1", "1.2.3", "--1"})
    EXPECT_FALSE(ParseFiniteDouble(bad)) << bad;
  EXPECT_EQ(ParseUInt64("18446744073709551615"), 18446744073709551615ull);
  for (const char* bad : {"-1", "18446744073709551616", "", " 7", "7 ", "0x7", "1e3"}) EXPECT_FALSE(ParseUInt64(bad)) << bad;
}

class CoreFileWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hallway_core_write_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string WriteError(const fs::path& file) {
    try {
      WriteFileAtomically(file, "bytes");
    } catch (const OutputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(CoreFileWrite, WritesWholeAndLeavesNoTemporary) {
  WriteFileAtomically(dir_ / "a.txt", "hello");
  WriteFileAtomically(dir_ / "a.txt", "hi");  // replaces
  std::ifstream in(dir_ / "a.txt");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "hi");
  EXPECT_FALSE(fs::exists(TemporaryFileFor(dir_ / "a.txt")));
}

TEST_F(CoreFileWrite, FailuresNameTheFileAndTheReason) {
  fs::create_directories(dir_ / "folder");
  EXPECT_EQ(WriteError(dir_ / "folder"), (dir_ / "folder").string() + ": cannot write: a folder of that name is in the way");
  EXPECT_EQ(WriteError(dir_ / "missing" / "a.txt"), (dir_ / "missing" / "a.txt").string() + ": cannot write: No such file or directory");
  std::ofstream(dir_ / "plain") << "x";
  EXPECT_EQ(WriteError(dir_ / "plain" / "a.txt"), (dir_ / "plain" / "a.txt").string() + ": cannot write: Not a directory");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) entries += e.path().extension() == ".tmp";
  EXPECT_EQ(entries, 0u);
}

TEST_F(CoreFileWrite, ReadingAFolderAsAFileIsBadInput) {
  try {
    ReadJsonFile(dir_);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + ": is a folder, not a file");
  }
}

}  // namespace
}  // namespace hallway
