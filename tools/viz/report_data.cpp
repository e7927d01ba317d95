#include "tools/viz/report_data.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "engine/core/error.h"
#include "tools/sweep/summary.h"

namespace hallway::viz {

namespace fs = std::filesystem;

namespace {

bool IsEvalDir(const fs::path& d) { return fs::exists(d / "score.json") && fs::exists(d / "summary.json"); }
bool IsSweepDir(const fs::path& d) { return fs::exists(d / "results.jsonl"); }

ReportInput Input(const fs::path& d) {
  const fs::path clean = d.lexically_normal() / "";
  const fs::path folder = clean.parent_path();
  std::string name = folder.filename().string();
  if (name == "run" && folder.has_parent_path()) name = folder.parent_path().filename().string();
  return {IsEvalDir(folder) ? ReportInputKind::kEval : ReportInputKind::kSweep, folder, name};
}

std::vector<fs::path> SortedSubfolders(const fs::path& d) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(d))
    if (e.is_directory()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string Join(const Json& reasons) {
  std::string s;
  for (const Json& r : reasons) s += (s.empty() ? "" : "; ") + r.get<std::string>();
  return s;
}

}  // namespace

std::vector<ReportInput> FindReportInputs(const std::vector<fs::path>& arguments) {
  std::vector<ReportInput> out;
  for (const fs::path& a : arguments) {
    if (!fs::is_directory(a)) ThrowInputError(a.string(), "not a folder");
    if (IsEvalDir(a) || IsSweepDir(a)) {
      out.push_back(Input(a));
      continue;
    }
    std::size_t found = 0;
    for (const fs::path& c : SortedSubfolders(a)) {
      if (IsEvalDir(c) || IsSweepDir(c)) {
        out.push_back(Input(c)), ++found;
        continue;
      }
      for (const fs::path& g : SortedSubfolders(c))
        if (IsEvalDir(g) || IsSweepDir(g)) out.push_back(Input(g)), ++found;
    }
    if (found == 0)
      ThrowInputError(a.string(), "neither an EVAL_DIR (score.json and summary.json: a run scored by `hallway eval`) nor a SWEEP_DIR (results.jsonl), nor a folder holding one");
  }
  return out;
}

Json EvalRunData(const ReportInput& input) {
  const Json score = ReadJsonFile(input.dir / "score.json");
  const Json summary = ReadJsonFile(input.dir / "summary.json");
  if (score.value("schema", "") != "hallway.score/1") ThrowInputError((input.dir / "score.json").string(), "schema: expected hallway.score/1");
  Json psm = Json::array(), aos = Json::array(), reasons = Json::array(), walls = Json::array(), prob = Json::array();
  Json angle = Json::array(), offset = Json::array(), endpoint = Json::array();
  std::map<int, double> map_probability;
  for (const Json& f : summary.value("per_frame", Json::array())) map_probability[f.value("frame", -1)] = f.value("map_probability", 0.0);
  for (const Json& f : score.at("frames")) {
    const Json& p = f.at("psm");
    const Json& a = f.at("aos");
    const bool pc = p.value("correct", false), ac = a.value("correct", false);
    psm.push_back(pc ? 1 : 0);
    aos.push_back(ac ? 1 : 0);
    std::string r;
    if (!pc) r += "PSM: " + Join(p.value("reasons", Json::array()));
    if (!ac) r += std::string(r.empty() ? "" : " | ") + "AOS: " + Join(a.value("reasons", Json::array()));
    reasons.push_back(r);
    walls.push_back(p.value("truth_walls", 0));
    prob.push_back(map_probability.count(f.value("frame", -1)) ? map_probability[f.value("frame", -1)] : 0.0);
    for (const Json& e : p.value("angle_errors", Json::array())) angle.push_back(e.get<double>() * 180.0 / 3.14159265358979323846);
    for (const Json& e : p.value("offset_errors", Json::array())) offset.push_back(e);
    for (const Json& e : p.value("endpoint_errors", Json::array())) endpoint.push_back(e);
  }
  return {{"name", input.name},
          {"dir", input.dir.string()},
          {"sequence", summary.value("sequence", "")},
          {"frames", psm.size()},
          {"headline", score.value("headline", Json::object())},
          {"tolerances", score.value("options", Json::object())},
          {"times_ms", summary.value("mean_times_ms", Json::object())},
          {"engine_ms_per_frame", summary.value("engine_ms_per_frame", Json())},
          {"psm", psm},
          {"aos", aos},
          {"reasons", reasons},
          {"truth_walls", walls},
          {"map_probability", prob},
          {"errors", {{"angle_deg", angle}, {"offset_m", offset}, {"endpoint_m", endpoint}}}};
}

Json SweepData(const ReportInput& input) {
  const std::vector<sweep::CaseResult> results = sweep::ReadResults({input.dir});
  sweep::SummaryOptions options;
  options.timing = true;
  Json summary = sweep::Summarize(results, {input.dir}, options);
  for (auto& [name, s] : summary["shrunk"].items()) {
    const fs::path folder = input.dir / "failures" / name;
    const Json f = ReadJsonFile(folder / "failure.json");
    s["replay"] = f.value("replay", "");
    s["folder"] = folder.string();
  }
  return {{"name", input.name}, {"dir", input.dir.string()}, {"summary", summary}};
}

std::vector<GalleryPick> PickWorstFrames(const std::vector<Json>& runs, int count) {
  struct Candidate {
    int rank, reasons, run, frame;
  };
  std::vector<Candidate> all;
  for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
    const Json& run = runs[static_cast<std::size_t>(r)];
    for (std::size_t i = 0; i < run.at("psm").size(); ++i) {
      const bool pc = run["psm"][i].get<int>() != 0, ac = run["aos"][i].get<int>() != 0;
      const int rank = (!pc && !ac) ? 3 : !ac ? 2 : !pc ? 1 : 0;
      if (rank == 0) continue;
      const std::string text = run["reasons"][i].get<std::string>();
      all.push_back({rank, static_cast<int>(std::count(text.begin(), text.end(), ';') + 1), r, static_cast<int>(i)});
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(b.rank, b.reasons, a.run, a.frame) < std::tie(a.rank, a.reasons, b.run, b.frame);
  });
  std::set<int> runs_with;
  for (const Candidate& c : all) runs_with.insert(c.run);
  const int cap = std::max(2, static_cast<int>(std::ceil(count / std::max<double>(1.0, runs_with.size()))));
  std::vector<GalleryPick> picks;
  std::map<int, int> per_run;
  for (const Candidate& c : all) {
    if (static_cast<int>(picks.size()) >= count) break;
    if (per_run[c.run] >= cap) continue;
    const bool near = std::any_of(picks.begin(), picks.end(), [&](const GalleryPick& p) { return p.run == c.run && std::abs(p.frame - c.frame) < 15; });
    if (near) continue;
    picks.push_back({c.run, c.frame});
    ++per_run[c.run];
  }
  return picks;
}

namespace {

Json Histogram(const std::vector<double>& values, int bins) {
  if (values.empty()) return nullptr;
  double hi = *std::max_element(values.begin(), values.end());
  if (!(hi > 0)) hi = 1e-9;
  Json edges = Json::array(), counts = Json::array();
  std::vector<int> c(static_cast<std::size_t>(bins), 0);
  for (double v : values) ++c[static_cast<std::size_t>(std::clamp(static_cast<int>(v / hi * bins), 0, bins - 1))];
  for (int k = 0; k <= bins; ++k) edges.push_back(hi * k / bins);
  for (int n : c) counts.push_back(n);
  return {{"edges", edges}, {"counts", counts}, {"values", values.size()}};
}

}  // namespace

Json ReportData(const std::vector<Json>& runs, const std::vector<Json>& sweeps) {
  int frames = 0, psm_ok = 0, aos_ok = 0, psm_wrong = 0, aos_ok_psm_wrong = 0;
  std::map<std::string, std::vector<double>> errors;
  struct Tally {
    int frames = 0, psm = 0, aos = 0;
  };
  std::map<int, Tally> by_walls;
  std::map<int, Tally> by_prob;  // quarter of [0, 1]
  for (const Json& run : runs) {
    for (std::size_t i = 0; i < run.at("psm").size(); ++i) {
      const bool pc = run["psm"][i].get<int>() != 0, ac = run["aos"][i].get<int>() != 0;
      ++frames, psm_ok += pc, aos_ok += ac;
      if (!pc) ++psm_wrong, aos_ok_psm_wrong += ac;
      for (Tally* t : {&by_walls[std::min(run["truth_walls"][i].get<int>(), 8)],
                       &by_prob[std::clamp(static_cast<int>(run["map_probability"][i].get<double>() * 4), 0, 3)]})
        ++t->frames, t->psm += pc, t->aos += ac;
    }
    for (const char* k : {"angle_deg", "offset_m", "endpoint_m"})
      for (const Json& e : run.at("errors").at(k)) errors[k].push_back(e.get<double>());
  }
  auto tally = [](const std::map<int, Tally>& m, auto label) {
    Json out = Json::array();
    for (const auto& [k, t] : m) out.push_back({{"bin", label(k)}, {"frames", t.frames}, {"psm", t.psm}, {"aos", t.aos}});
    return out;
  };
  Json hist = Json::object();
  for (const char* k : {"angle_deg", "offset_m", "endpoint_m"}) hist[k] = Histogram(errors[k], 20);
  auto fraction = [](int a, int b) { return b ? Json(static_cast<double>(a) / b) : Json(nullptr); };
  // The page shows the errors as the histograms; each value stays in its score.json.
  Json shown = Json::array();
  for (const Json& run : runs) {
    Json r = run;
    r.erase("errors");
    shown.push_back(r);
  }
  return {{"seed", {{"psm_correct", 0.9218}, {"aos_correct_when_psm_wrong", 0.7372}}},
          {"pooled",
           {{"frames", frames},
            {"psm_correct", fraction(psm_ok, frames)},
            {"aos_correct", fraction(aos_ok, frames)},
            {"psm_wrong_frames", psm_wrong},
            {"aos_correct_when_psm_wrong", fraction(aos_ok_psm_wrong, psm_wrong)}}},
          {"runs", shown},
          {"sweeps", sweeps},
          {"histograms", hist},
          {"accuracy_bins",
           {{"truth_walls", tally(by_walls, [](int k) { return k >= 8 ? std::string("8+") : std::to_string(k); })},
            {"map_probability", tally(by_prob, [](int k) { return std::to_string(k * 25) + "-" + std::to_string(k * 25 + 25) + "%"; })}}}};
}

}  // namespace hallway::viz
