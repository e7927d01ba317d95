// The report's inputs and data from hand-written score.json / summary.json
// and sweep results, and the page written from them (the page in a real
// browser: tests/report/browser_test.sh, label slow-report).
#include "tools/viz/report.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <iterator>

#include "engine/core/error.h"
#include "tools/sweep/case_run.h"

namespace hallway::viz {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A scored run of `n` frames; `psm_wrong` / `aos_wrong` frames get reasons.
void WriteEvalDir(const fs::path& run, int n, const std::vector<int>& psm_wrong, const std::vector<int>& aos_wrong) {
  fs::create_directories(run);
  Json frames = Json::array(), per_frame = Json::array();
  int psm_ok = 0, aos_ok = 0;
  for (int i = 0; i < n; ++i) {
    const bool pw = std::count(psm_wrong.begin(), psm_wrong.end(), i) > 0, aw = std::count(aos_wrong.begin(), aos_wrong.end(), i) > 0;
    psm_ok += !pw, aos_ok += !aw;
    frames.push_back({{"frame", i},
                      {"psm", {{"correct", !pw}, {"reasons", pw ? Json{"truth wall 3 unmatched", "2 estimate walls unmatched"} : Json::array()},
                               {"truth_walls", 2 + i % 3}, {"angle_errors", {0.01, 0.02}}, {"offset_errors", {0.05}}, {"endpoint_errors", {0.1, 0.2}}}},
                      {"aos", {{"correct", !aw}, {"reasons", aw ? Json{"4 opportunities, truth has 3"} : Json::array()}}}});
    per_frame.push_back({{"frame", i}, {"map_probability", 0.9}});
  }
  std::ofstream(run / "score.json") << Json{{"schema", "hallway.score/1"},
                                            {"frames", frames},
                                            {"options", {{"angle_tolerance", 0.087}}},
                                            {"headline", {{"psm_correct", static_cast<double>(psm_ok) / n}, {"aos_correct", static_cast<double>(aos_ok) / n},
                                                          {"aos_correct_when_psm_wrong", nullptr}, {"median_angle_error", 0.01},
                                                          {"median_offset_error", nullptr}}}}
                                              .dump();
  std::ofstream(run / "summary.json") << Json{{"schema", "hallway.run/1"}, {"sequence", (run.parent_path() / "sequence").string()},
                                              {"frames", n}, {"engine_ms_per_frame", 20.5},
                                              {"mean_times_ms", {{"tracking", 7.0}, {"lines", 9.0}, {"boundaries", 0.5}, {"filter", 3.8}, {"aos", 0.04}}},
                                              {"per_frame", per_frame}}
                                                .dump();
}

void WriteSweepDir(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream out(dir / "results.jsonl");
  for (int i = 0; i < 3; ++i) {
    sweep::CaseResult r;
    r.index = i;
    r.family = i == 2 ? "T" : "L";
    r.params = {{"width", 1.0 + i}};
    r.bins = {{"width", i}};
    if (i == 1) sweep::AddFailure(r, {"truth", "found-twice", 3, "two unnavigable opportunities at 90 deg"});
    r.times = {{"gen", 0.1}, {"total", 0.3}, {"process", 1.0}};
    // The engine's stage: 10 frames a case, 2 of them PSM-correct, all but 3 AOS-correct.
    r.figures = {{"engine_scored_frames", 10}, {"engine_frames", 10}, {"engine_psm_correct_frames", 2}, {"engine_aos_correct_frames", 7},
                 {"engine_psm_wrong_frames", 8}, {"engine_aos_correct_psm_wrong_frames", 5}};
    out << sweep::ToJson(r).dump() << "\n";
  }
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hallway_report_test_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    WriteEvalDir(dir_ / "demo" / "B-2" / "run", 5, {}, {2});
    WriteEvalDir(dir_ / "demo" / "A-1" / "run", 40, {5, 6, 30}, {5, 6});
    WriteSweepDir(dir_ / "sweep");
    std::ofstream(dir_ / "chart.js") << "/* a stand-in for Chart.js */";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Report, FindsEvalAndSweepFoldersAndRefusesOthers) {
  const std::vector<ReportInput> in = FindReportInputs({dir_ / "demo", dir_ / "sweep"});
  ASSERT_EQ(in.size(), 3u);
  EXPECT_EQ(in[0].name, "A-1");
  EXPECT_EQ(in[0].kind, ReportInputKind::kEval);
  EXPECT_EQ(in[1].name, "B-2");
  EXPECT_EQ(in[2].name, "sweep");
  EXPECT_EQ(in[2].kind, ReportInputKind::kSweep);
  EXPECT_EQ(FindReportInputs({dir_ / "demo" / "A-1" / "run"}).at(0).name, "A-1");
  fs::create_directories(dir_ / "empty");
  EXPECT_THROW(FindReportInputs({dir_ / "empty"}), InputError);
  EXPECT_THROW(FindReportInputs({dir_ / "nowhere"}), InputError);
}

TEST_F(Report, RunDataHoldsVerdictsReasonsErrorsAndPoolsFrameWeighted) {
  const std::vector<ReportInput> in = FindReportInputs({dir_ / "demo"});
  const Json a = EvalRunData(in[0]), b = EvalRunData(in[1]);
  EXPECT_EQ(a.at("frames"), 40);
  EXPECT_EQ(a.at("psm")[5], 0);
  EXPECT_EQ(a.at("psm")[4], 1);
  EXPECT_EQ(a.at("reasons")[5], "PSM: truth wall 3 unmatched; 2 estimate walls unmatched | AOS: 4 opportunities, truth has 3");
  EXPECT_EQ(a.at("reasons")[30], "PSM: truth wall 3 unmatched; 2 estimate walls unmatched");
  EXPECT_EQ(a.at("reasons")[4], "");
  EXPECT_EQ(a.at("errors").at("angle_deg").size(), 80u);
  EXPECT_NEAR(a.at("errors").at("angle_deg")[0].get<double>(), 0.01 * 180 / 3.14159265358979323846, 1e-9);
  EXPECT_EQ(a.at("times_ms").at("filter"), 3.8);

  const Json data = ReportData({a, b}, {});
  const Json& p = data.at("pooled");
  EXPECT_EQ(p.at("frames"), 45);
  EXPECT_NEAR(p.at("psm_correct").get<double>(), 42.0 / 45.0, 1e-12);
  EXPECT_NEAR(p.at("aos_correct").get<double>(), 42.0 / 45.0, 1e-12);
  EXPECT_NEAR(p.at("aos_correct_when_psm_wrong").get<double>(), 1.0 / 3.0, 1e-12);  // of frames 5, 6, 30 only 30's AOS is right
  EXPECT_EQ(data.at("seed").at("psm_correct"), 0.9218);
  const Json& hist = data.at("histograms").at("endpoint_m");
  int total = 0;
  for (const Json& c : hist.at("counts")) total += c.get<int>();
  EXPECT_EQ(total, 90);
  EXPECT_EQ(hist.at("edges").size(), 21u);
  int binned = 0;
  for (const Json& t : data.at("accuracy_bins").at("truth_walls")) binned += t.at("frames").get<int>();
  EXPECT_EQ(binned, 45);
}

TEST_F(Report, WorstFramesComeFirstAndSpreadOut) {
  const std::vector<ReportInput> in = FindReportInputs({dir_ / "demo"});
  const std::vector<Json> runs = {EvalRunData(in[0]), EvalRunData(in[1])};
  const std::vector<GalleryPick> picks = PickWorstFrames(runs, 3);
  ASSERT_EQ(picks.size(), 3u);
  EXPECT_EQ(picks[0].run, 0);  // both wrong
  EXPECT_EQ(picks[0].frame, 5);
  EXPECT_EQ(picks[1].run, 1);  // the AOS wrong
  EXPECT_EQ(picks[1].frame, 2);
  EXPECT_EQ(picks[2].run, 0);  // frame 6 is too near 5
  EXPECT_EQ(picks[2].frame, 30);
  EXPECT_TRUE(PickWorstFrames(runs, 0).empty());
}

TEST_F(Report, PageHoldsTheHeadlineTheDataAndTheChartLibrary) {
  ReportOptions options;
  options.gallery = 0;  // the gallery's rows need sequences (the CLI test and the browser test draw them)
  options.chart_js = dir_ / "chart.js";
  const ReportResult r = WriteReport(FindReportInputs({dir_ / "demo", dir_ / "sweep"}), dir_ / "report", options);
  EXPECT_EQ(r.runs, 2);
  EXPECT_EQ(r.sweeps, 1);
  EXPECT_EQ(r.frames, 45);
  const std::string page = Slurp(r.page);
  for (const char* s : {"92.18%", "73.72%", "A-1", "B-2", "93.33%", "found-twice", "<script src=\"chart.min.js\">", "const R = {"}) EXPECT_NE(page.find(s), std::string::npos) << s;
  EXPECT_EQ(page.find("@DATA@"), std::string::npos);
  EXPECT_EQ(page.find("@HEADLINE@"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);  // nothing from the network
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(Slurp(dir_ / "report" / "chart.min.js"), "/* a stand-in for Chart.js */");
  const Json data = Json::parse(Slurp(dir_ / "report" / "report.json"));
  EXPECT_EQ(data.at("runs").size(), 2u);
  EXPECT_EQ(data.at("sweeps").at(0).at("summary").at("cases"), 3);
  // The engine's accuracy over the sweep's 30 frames in the headline: 20%, 70%, 62.5% of the 24 PSM-wrong ones.
  const std::size_t engine_row = page.find("sweep: the engine</td><td>30</td>");
  ASSERT_NE(engine_row, std::string::npos);
  EXPECT_NE(page.find("20.00%</td><td>70.00%</td><td>62.50%", engine_row), std::string::npos);

  options.chart_js = dir_ / "missing.js";
  EXPECT_THROW(WriteReport(FindReportInputs({dir_ / "demo"}), dir_ / "report2", options), InputError);
}

}  // namespace
}  // namespace hallway::viz
