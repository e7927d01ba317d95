// The engine's command line (`hallway run`, `eval`, `viz`, `report`) as users run it.
// The engine reads only images, intrinsics and poses: a copy of a sequence
// without depth/, labels/, truth/ and world.json gives the same estimates,
// byte for byte, and so do 1 and 2 threads.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tools/viz/video.h"

namespace hallway {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

class EngineCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("hallway_engine_cli_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(Run("gen --layout T --seed 3 --out " + P("t")), 0);
    ASSERT_EQ(Run("render " + P("t/world.json") + " --route auto --width 241 --height 100 --max-frames 40 --out " + P("seq")), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string P(const std::string& name) { return (dir_ / name).string(); }
  static int Run(const std::string& args, std::string* err = nullptr) {
    const fs::path e = dir_ / "stderr.txt";
    const std::string cmd = std::string("'") + HALLWAY_CLI + "' " + args + " > /dev/null 2> '" + e.string() + "'";
    const int raw = std::system(cmd.c_str());
    if (err) *err = Slurp(e);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  // Every NNNNNN.json of two runs, equal byte for byte.
  static void ExpectSameEstimates(const std::string& a, const std::string& b) {
    int n = 0;
    for (const auto& entry : fs::directory_iterator(P(a))) {
      const std::string name = entry.path().filename().string();
      if (name == "summary.json" || name == "score.json") continue;
      ++n;
      EXPECT_EQ(Slurp(entry.path()), Slurp(fs::path(P(b)) / name)) << name;
    }
    EXPECT_EQ(n, 40);
  }
  static fs::path dir_;
};
fs::path EngineCli::dir_;

TEST_F(EngineCli, ReadsNothingButImagesIntrinsicsAndPoses) {
  fs::copy(P("seq"), P("bare"), fs::copy_options::recursive);
  for (const char* gone : {"depth", "labels", "truth", "world.json"}) fs::remove_all(fs::path(P("bare")) / gone);
  ASSERT_EQ(Run("run " + P("seq") + " --out " + P("run_full") + " --quiet"), 0);
  std::string err;
  ASSERT_EQ(Run("run " + P("bare") + " --out " + P("run_bare") + " --quiet", &err), 0) << err;
  ExpectSameEstimates("run_full", "run_bare");
}

TEST_F(EngineCli, SameBytesForOneAndTwoThreads) {
  ASSERT_EQ(Run("run " + P("seq") + " --out " + P("run_1") + " --quiet --threads 1"), 0);
  ASSERT_EQ(Run("run " + P("seq") + " --out " + P("run_2") + " --quiet --threads 2"), 0);
  ExpectSameEstimates("run_1", "run_2");
}

TEST_F(EngineCli, DatasetFolderOfImagesAndPosesRuns) {
  // The seed dataset's style: images + pose.txt (id x y theta), the camera from a flag.
  fs::create_directories(P("dataset"));
  fs::copy(fs::path(P("seq")) / "rgb", fs::path(P("dataset")) / "rgb", fs::copy_options::recursive);
  fs::copy_file(fs::path(P("seq")) / "pose.txt", fs::path(P("dataset")) / "pose.txt");
  std::string err;
  ASSERT_EQ(Run("run " + P("dataset") + " --camera " + P("seq/camera.json") + " --out " + P("run_dataset") + " --quiet", &err), 0) << err;
  ASSERT_EQ(Run("run " + P("seq") + " --out " + P("run_ref") + " --quiet"), 0);
  // Camera poses rebuilt from pose.txt differ from groundtruth.txt's in the
  // last digits, so the models agree to a micrometre, not to the byte.
  for (int i = 0; i < 40; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.json", i);
    const auto a = nlohmann::json::parse(Slurp(fs::path(P("run_ref")) / name));
    const auto b = nlohmann::json::parse(Slurp(fs::path(P("run_dataset")) / name));
    const auto& wa = a.at("psm").at("walls");
    const auto& wb = b.at("psm").at("walls");
    ASSERT_EQ(wa.size(), wb.size()) << name;
    for (std::size_t w = 0; w < wa.size(); ++w) {
      ASSERT_EQ(wa[w].at("segments").size(), wb[w].at("segments").size()) << name;
      for (std::size_t k = 0; k < wa[w].at("segments").size(); ++k)
        for (int e = 0; e < 2; ++e) {
          const auto& ea = wa[w].at("segments")[k][e];
          const auto& eb = wb[w].at("segments")[k][e];
          EXPECT_EQ(ea.at("type"), eb.at("type")) << name;
          EXPECT_NEAR(ea.at("x").get<double>(), eb.at("x").get<double>(), 1e-6) << name;
          EXPECT_NEAR(ea.at("y").get<double>(), eb.at("y").get<double>(), 1e-6) << name;
        }
    }
    EXPECT_EQ(a.at("aos").at("opportunities").size(), b.at("aos").at("opportunities").size()) << name;
  }
}

TEST_F(EngineCli, EvalScoresAndVizDraws) {
  ASSERT_EQ(Run("run " + P("seq") + " --out " + P("run_eval") + " --quiet"), 0);
  ASSERT_EQ(Run("eval " + P("seq") + " " + P("run_eval")), 0);
  const auto score = nlohmann::json::parse(Slurp(fs::path(P("run_eval")) / "score.json"));
  EXPECT_EQ(score.at("schema"), "hallway.score/1");
  EXPECT_EQ(score.at("frames").size(), 40u);
  EXPECT_TRUE(score.at("headline").contains("psm_correct"));
  ASSERT_EQ(Run("viz " + P("run_eval") + " --frame 30 --png " + P("f30.png")), 0);
  const cv::Mat row = cv::imread(P("f30.png"));
  // 241 x 100 images: the image, two 100 x 100 map panels and the rules; notes and legend below.
  EXPECT_EQ(row.cols, 241 + 2 * 100 + 2 + 1);
  EXPECT_GT(row.rows, 100);

  // The video: every frame's row at the sequence's rate.
  std::string err;
  ASSERT_EQ(Run("viz " + P("run_eval") + " --video " + P("run.mp4"), &err), 0) << err;
  EXPECT_NE(err.find("40/40 frames"), std::string::npos) << err;  // progress
  const std::optional<viz::VideoInfo> video = viz::ProbeVideo(P("run.mp4"));
  ASSERT_TRUE(video.has_value());
  EXPECT_EQ(video->frames, 40);
  EXPECT_EQ(video->size, row.size());
  const auto manifest = nlohmann::json::parse(Slurp(fs::path(P("seq")) / "manifest.json"));
  EXPECT_NEAR(video->fps, manifest.at("fps").get<double>(), 1e-6);

  // The report page of the run, with its gallery of worst frames.
  ASSERT_EQ(Run("report " + P("run_eval") + " --out " + P("report") + " --gallery 2", &err), 0) << err;
  const std::string page = Slurp(fs::path(P("report")) / "index.html");
  EXPECT_NE(page.find("92.18%"), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::path(P("report")) / "chart.min.js"));
  const auto data = nlohmann::json::parse(Slurp(fs::path(P("report")) / "report.json"));
  EXPECT_EQ(data.at("runs").at(0).at("frames"), 40);
  for (const auto& g : data.at("gallery")) {
    const cv::Mat shown = cv::imread((fs::path(P("report")) / g.at("png").get<std::string>()).string());
    EXPECT_EQ(shown.size(), row.size());
    EXPECT_NE(page.find(g.at("png").get<std::string>()), std::string::npos);
  }

  // Bad input: one line, exit 2.
  EXPECT_EQ(Run("viz " + P("run_eval") + " --frame 30", &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(Run("viz " + P("run_eval") + " --video " + P("run.gif"), &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(Run("report " + P("t") + " --out " + P("report2"), &err), 2);
  EXPECT_NE(err.find("EVAL_DIR"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST_F(EngineCli, BadInputIsOneLineAndExitTwo) {
  std::string err;
  EXPECT_EQ(Run("run " + P("nowhere") + " --out " + P("r"), &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  std::ofstream(P("bad_options.json")) << R"({"filter": {"wall_log_prior": "high"}})";
  EXPECT_EQ(Run("run " + P("seq") + " --out " + P("r") + " --options " + P("bad_options.json"), &err), 2);
  EXPECT_NE(err.find("filter.wall_log_prior"), std::string::npos) << err;
  std::ofstream(P("typo.json")) << R"({"filter": {"wall_prior": 1}})";
  EXPECT_EQ(Run("run " + P("seq") + " --out " + P("r") + " --options " + P("typo.json"), &err), 2);
  EXPECT_NE(err.find("wall_prior"), std::string::npos) << err;
  EXPECT_EQ(Run("eval " + P("seq") + " " + P("t"), &err), 2);  // no estimates there
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace
}  // namespace hallway
