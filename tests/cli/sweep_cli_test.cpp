// `hallway sweep` as its users run it: a small sweep run whole and in
// shards gives one summary; failures (an injected check, a crash, a hang)
// are recorded and shrunk while the sweep goes on; an interrupted sweep
// resumes; one case rebuilds by itself.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace hallway {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string ReadText(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::vector<std::string> Lines(const fs::path& path) {
  std::ifstream f(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(f, line);) out.push_back(line);
  return out;
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("hallway_sweep_cli_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Run(const std::string& args, std::string* err = nullptr) const {
    const fs::path e = dir_ / "stderr.txt";
    const std::string cmd = std::string("'") + HALLWAY_CLI + "' " + args + " > '" + (dir_ / "stdout.txt").string() + "' 2> '" + e.string() + "'";
    const int raw = std::system(cmd.c_str());
    if (err) *err = ReadText(e);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  // The small example sweep with `extra` fields merged in, written to DIR/name.
  std::string SweepFile(const std::string& name, const Json& extra = Json::object()) const {
    Json j = Json::parse(ReadText(fs::path(HALLWAY_SOURCE_DIR) / "tools/sweep/examples/small.json"));
    j.merge_patch(extra);
    const fs::path p = dir_ / name;
    std::ofstream(p) << j.dump(2);
    return p.string();
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(SweepCli, ShardsMergeIntoTheUnshardedSummary) {
  const std::string sweep = SweepFile("small.json", {{"cases", 8}});
  std::string err;
  ASSERT_EQ(Run("sweep " + sweep + " --out " + Path("whole") + " --jobs 2", &err), 0) << err;
  EXPECT_EQ(Lines(dir_ / "whole" / "results.jsonl").size(), 8u);
  std::string shards;
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(Run("sweep " + sweep + " --out " + Path("shard" + std::to_string(k)) + " --shard " + std::to_string(k) + "/3", &err), 0) << err;
    shards += " " + Path("shard" + std::to_string(k));
  }
  EXPECT_EQ(Lines(dir_ / "shard1" / "results.jsonl").size(), 3u);  // 1, 4, 7
  ASSERT_EQ(Run("sweep merge " + Path("whole") + " --out " + Path("a.json") + " --no-timing", &err), 0) << err;
  ASSERT_EQ(Run("sweep merge" + shards + " --out " + Path("b.json") + " --no-timing", &err), 0) << err;
  const std::string a = ReadText(dir_ / "a.json"), b = ReadText(dir_ / "b.json");
  EXPECT_EQ(Json::parse(a)["cases"], 8);
  // The engine stage ran on every case; its pooled figures are in both summaries alike.
  const Json sa = Json::parse(a);
  EXPECT_EQ(sa["engine"]["cases"], 8);
  EXPECT_GT(sa["engine"]["frames"].get<int>(), 8);
  EXPECT_TRUE(sa["engine"]["psm_percent"].is_number());
  for (const auto& [family, f] : sa["families"].items()) EXPECT_GT(f["engine"]["frames"].get<int>(), 0) << family;
  for (const std::string& line : Lines(dir_ / "whole" / "results.jsonl")) {
    const Json r = Json::parse(line);
    EXPECT_EQ(r["figures"]["engine_frames"], r["figures"]["frames"]) << line;
    EXPECT_GT(r["times"]["engine"].get<double>(), 0.0) << line;
  }
  EXPECT_EQ(a, b);
  EXPECT_EQ(ReadText(dir_ / "a.txt"), ReadText(dir_ / "b.txt"));
  // With timing, the summary also says where the time went.
  ASSERT_EQ(Run("sweep merge" + shards + " --out " + Path("c.json"), &err), 0) << err;
  const Json c = Json::parse(ReadText(dir_ / "c.json"));
  EXPECT_GT(c["timing"]["seconds"]["sequence"].get<double>(), 0.0);
  EXPECT_GT(c["timing"]["seconds"]["engine_run"].get<double>(), 0.0);
  EXPECT_GT(c["timing"]["engine_ms_per_frame"].get<double>(), 0.0);
  EXPECT_EQ(c["timing"]["slowest"].size(), 8u);
}

TEST_F(SweepCli, FailuresAreShrunkAndTheSweepGoesOn) {
  // The injected check fails every world with more than 3 nodes (of
  // corridor, dead end, L, T, plus: the T's 4 and the plus's 5): the
  // shrinker must find smaller worlds that still fail.
  const std::string sweep = SweepFile("inject.json", {{"cases", 5}, {"testing", {{"fail_above_nodes", 3}}}});
  std::string err;
  ASSERT_EQ(Run("sweep " + sweep + " --out " + Path("out") + " --jobs 2 --shrink-attempts 6", &err), 0) << err;
  int failed = 0;
  for (const std::string& line : Lines(dir_ / "out" / "results.jsonl")) {
    const Json r = Json::parse(line);
    const bool big = r["figures"]["nodes"].get<int>() > 3;
    EXPECT_EQ(r["verdict"], big ? "fail" : "pass") << line;
    if (!big) continue;
    ++failed;
    EXPECT_EQ(r["reason"], "inject/nodes");
    char name[16];
    std::snprintf(name, sizeof name, "c%07d", r["case"].get<int>());
    const fs::path d = dir_ / "out" / "failures" / name;
    ASSERT_TRUE(fs::exists(d / "world.json")) << d;
    const Json failure = Json::parse(ReadText(d / "failure.json"));
    EXPECT_EQ(failure["still_fails_as"], "inject/nodes");
    EXPECT_GT(failure["shrunk"]["nodes"].get<int>(), 3);
    EXPECT_LE(failure["shrunk"]["nodes"].get<int>(), failure["original"]["nodes"].get<int>());
    EXPECT_EQ(failure["shrunk"]["frames"], 1);
    EXPECT_EQ(failure["shrunk"]["richness"], 0.0);
    // The shrunk case fails the same way when run by itself.
    EXPECT_EQ(Run("sweep case --case " + (d / "case.json").string() + " --out " + Path("again")), 1);
    EXPECT_EQ(Json::parse(ReadText(dir_ / "again" / "result.json"))["reason"], "inject/nodes");
  }
  EXPECT_EQ(failed, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "scratch"));  // passing cases leave nothing behind
}

TEST_F(SweepCli, ACrashAndAHangAreRecordedWithTheirReason) {
  std::string err;
  const std::string crash = SweepFile("crash.json", {{"cases", 3}, {"testing", {{"crash", true}}}});
  ASSERT_EQ(Run("sweep " + crash + " --out " + Path("crash") + " --no-shrink", &err), 0) << err;
  const auto lines = Lines(dir_ / "crash" / "results.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  for (const std::string& l : lines) EXPECT_EQ(Json::parse(l)["reason"], "crash/signal-6") << l;
  const std::string hang = SweepFile("hang.json", {{"cases", 2}, {"testing", {{"hang", true}}}});
  ASSERT_EQ(Run("sweep " + hang + " --out " + Path("hang") + " --no-shrink --timeout 1 --jobs 2", &err), 0) << err;
  for (const std::string& l : Lines(dir_ / "hang" / "results.jsonl")) EXPECT_EQ(Json::parse(l)["reason"], "timeout/timeout") << l;
  EXPECT_EQ(Lines(dir_ / "hang" / "results.jsonl").size(), 2u);
}

TEST_F(SweepCli, AnInterruptedSweepResumes) {
  const std::string sweep = SweepFile("small.json", {{"cases", 5}});
  std::string err;
  ASSERT_EQ(Run("sweep " + sweep + " --out " + Path("out"), &err), 0) << err;
  auto lines = Lines(dir_ / "out" / "results.jsonl");
  ASSERT_EQ(lines.size(), 5u);
  // Drop case 3's line and tear the last one, as a killed sweep leaves them.
  std::ofstream f(dir_ / "out" / "results.jsonl", std::ios::trunc);
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (Json::parse(lines[i])["case"] != 3) f << (i + 1 == lines.size() ? lines[i].substr(0, 20) : lines[i] + "\n");
  f.close();
  ASSERT_EQ(Run("sweep " + sweep + " --out " + Path("out"), &err), 0) << err;
  std::set<int> cases;
  const auto after = Lines(dir_ / "out" / "results.jsonl");
  for (const std::string& l : after) cases.insert(Json::parse(l)["case"].get<int>());  // the torn line was cut off
  EXPECT_EQ(after.size(), 5u);
  EXPECT_EQ(cases, (std::set<int>{0, 1, 2, 3, 4}));
  EXPECT_NE(ReadText(dir_ / "stdout.txt").find("(3 done before)"), std::string::npos) << ReadText(dir_ / "stdout.txt");
}

TEST_F(SweepCli, OneCaseRebuildsByItself) {
  const std::string sweep = SweepFile("small.json");
  std::string err;
  ASSERT_EQ(Run("sweep case " + sweep + " --index 5 --out " + Path("a") + " --write-sequence", &err), 0) << err;
  ASSERT_EQ(Run("sweep case " + sweep + " --index 5 --out " + Path("b") + " --write-sequence", &err), 0) << err;
  EXPECT_EQ(ReadText(dir_ / "a" / "case.json"), ReadText(dir_ / "b" / "case.json"));
  EXPECT_EQ(ReadText(dir_ / "a" / "sequence" / "truth" / "000003.json"), ReadText(dir_ / "b" / "sequence" / "truth" / "000003.json"));
  EXPECT_EQ(Run("sweep case --case " + Path("a/case.json") + " --out " + Path("c") + " --write-sequence", &err), 0) << err;
  EXPECT_EQ(ReadText(dir_ / "a" / "sequence" / "rgb" / "000002.png"), ReadText(dir_ / "c" / "sequence" / "rgb" / "000002.png"));
  // By default the case runs in memory: nothing but case.json and result.json, the same verdict and engine counts.
  EXPECT_EQ(Run("sweep case --case " + Path("a/case.json") + " --out " + Path("m"), &err), 0) << err;
  EXPECT_FALSE(fs::exists(dir_ / "m" / "sequence"));
  EXPECT_FALSE(fs::exists(dir_ / "m" / "run"));
  const Json on_disk = Json::parse(ReadText(dir_ / "a" / "result.json")), in_memory = Json::parse(ReadText(dir_ / "m" / "result.json"));
  EXPECT_EQ(in_memory["verdict"], on_disk["verdict"]);
  for (const char* k : {"frames", "truth_frames", "engine_scored_frames", "engine_psm_correct_frames", "engine_aos_correct_frames"})
    EXPECT_EQ(in_memory["figures"][k], on_disk["figures"][k]) << k;
}

TEST_F(SweepCli, BadInputIsOneLineAndExitTwo) {
  std::string err;
  EXPECT_EQ(Run("sweep " + Path("missing.json") + " --out " + Path("o"), &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  const std::string sweep = SweepFile("small.json");
  EXPECT_EQ(Run("sweep " + sweep + " --out " + Path("o") + " --shard 3/3", &err), 2);
  EXPECT_NE(err.find("--shard"), std::string::npos) << err;
  EXPECT_EQ(Run("sweep case " + sweep + " --index 99 --out " + Path("o"), &err), 2);
  EXPECT_NE(err.find("--index"), std::string::npos) << err;
  EXPECT_EQ(Run("sweep merge " + Path("nothing") + " --out " + Path("s.json"), &err), 2);
  EXPECT_NE(err.find("results.jsonl"), std::string::npos) << err;
}

}  // namespace
}  // namespace hallway
