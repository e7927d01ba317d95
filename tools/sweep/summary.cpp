#include "tools/sweep/summary.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/core/error.h"
#include "tools/sweep/sweep_run.h"

namespace hallway::sweep {
namespace {

namespace fs = std::filesystem;

// The engine's accuracy over the frames of the cases that ran it, pooled
// from the per-case frame counts (so any grouping of cases, any shards,
// gives the same figures).
struct EngineTally {
  int cases = 0, frames = 0, psm_ok = 0, aos_ok = 0, psm_wrong = 0, aos_ok_psm_wrong = 0;
  double engine_ms = 0.0;  // sum over frames
  void Add(const CaseResult& r) {
    const auto f = r.figures.find("engine_scored_frames");
    if (f == r.figures.end()) return;
    auto count = [&](const char* key) {
      const auto v = r.figures.find(key);
      return v == r.figures.end() ? 0 : static_cast<int>(v->second);
    };
    ++cases;
    frames += static_cast<int>(f->second);
    psm_ok += count("engine_psm_correct_frames");
    aos_ok += count("engine_aos_correct_frames");
    psm_wrong += count("engine_psm_wrong_frames");
    aos_ok_psm_wrong += count("engine_aos_correct_psm_wrong_frames");
    const auto ms = r.figures.find("engine_ms_per_frame");
    if (ms != r.figures.end()) engine_ms += ms->second * count("engine_frames");
  }
  Json ToJson() const {
    auto pct = [](int a, int b) { return b > 0 ? Json(100.0 * a / b) : Json(nullptr); };
    return {{"cases", cases},
            {"frames", frames},
            {"psm_percent", pct(psm_ok, frames)},
            {"aos_percent", pct(aos_ok, frames)},
            {"aos_psm_wrong_percent", pct(aos_ok_psm_wrong, psm_wrong)},
            {"psm_wrong_frames", psm_wrong}};
  }
};

struct Tally {
  int cases = 0;
  int passed = 0;
  double lo = 1e300, hi = -1e300;  // parameter values seen
  std::map<std::string, int> reasons;
  EngineTally engine;
  void Add(const CaseResult& r) {
    ++cases;
    passed += r.passed ? 1 : 0;
    if (!r.passed) ++reasons[r.reason];
    engine.Add(r);
  }
  Json ToJson(bool with_range) const {
    Json j = {{"cases", cases}, {"passed", passed}, {"accuracy", cases ? static_cast<double>(passed) / cases : 0.0}};
    if (!reasons.empty()) j["failures"] = reasons;
    if (with_range) j["values"] = {lo, hi};
    if (engine.cases > 0) j["engine"] = engine.ToJson();
    return j;
  }
};

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::vector<CaseResult> ReadResults(const std::vector<fs::path>& dirs) {
  std::map<int, CaseResult> by_index;
  for (const fs::path& dir : dirs) {
    const fs::path file = dir / "results.jsonl";
    if (!fs::exists(file)) ThrowInputError(dir.string(), "no results.jsonl (not a sweep output folder)");
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
      Json j;
      try {
        j = Json::parse(line);
      } catch (const std::exception&) {
        continue;  // a torn last line of an interrupted run
      }
      CaseResult r = WithFileContext(file, [&] { return CaseResultFromJson(JsonReader(j, "")); });
      by_index.emplace(r.index, std::move(r));
    }
  }
  std::vector<CaseResult> out;
  for (auto& [i, r] : by_index) out.push_back(std::move(r));
  return out;
}

Json Summarize(const std::vector<CaseResult>& results, const std::vector<fs::path>& dirs, const SummaryOptions& options) {
  Tally all;
  std::map<std::string, Tally> families;
  std::map<std::string, std::map<std::string, std::map<int, Tally>>> bins;  // family -> param -> bin
  std::map<std::string, std::vector<int>> reason_cases;
  for (const CaseResult& r : results) {
    all.Add(r);
    families[r.family].Add(r);
    for (const auto& [param, bin] : r.bins) {
      Tally& t = bins[r.family][param][bin];
      t.Add(r);
      const auto v = r.params.find(param);
      if (v != r.params.end()) t.lo = std::min(t.lo, v->second), t.hi = std::max(t.hi, v->second);
    }
    if (!r.passed) reason_cases[r.reason].push_back(r.index);
  }
  Json j = {{"schema", kSummarySchema}, {"cases", all.cases}, {"passed", all.passed},
            {"accuracy", all.cases ? static_cast<double>(all.passed) / all.cases : 0.0}};
  if (all.engine.cases > 0) j["engine"] = all.engine.ToJson();
  int first = -1, last = -1;
  for (const CaseResult& r : results) {
    first = first < 0 ? r.index : std::min(first, r.index);
    last = std::max(last, r.index);
  }
  j["first_case"] = first;
  j["last_case"] = last;
  Json fam = Json::object();
  for (const auto& [name, t] : families) fam[name] = t.ToJson(false);
  j["families"] = fam;
  Json jb = Json::object();
  for (const auto& [family, params] : bins)
    for (const auto& [param, per_bin] : params) {
      Json arr = Json::array();
      for (const auto& [bin, t] : per_bin) {
        Json e = t.ToJson(true);
        e["bin"] = bin;
        arr.push_back(e);
      }
      jb[family][param] = arr;
    }
  j["bins"] = jb;
  Json reasons = Json::object();
  for (auto& [reason, cases] : reason_cases) {
    std::sort(cases.begin(), cases.end());
    std::vector<int> shown(cases.begin(), cases.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(cases.size(), 10)));
    reasons[reason] = {{"count", cases.size()}, {"cases", shown}};
  }
  j["failures"] = reasons;
  // The shrunk failures found in the folders.
  Json shrunk = Json::object();
  for (const CaseResult& r : results) {
    if (r.passed) continue;
    for (const fs::path& dir : dirs) {
      const fs::path f = dir / "failures" / CaseName(r.index) / "failure.json";
      if (!fs::exists(f)) continue;
      const Json s = ReadJsonFile(f);
      shrunk[CaseName(r.index)] = {{"reason", s.value("reason", "")}, {"still_fails_as", s.value("still_fails_as", "")},
                                   {"original", s.value("original", Json())}, {"shrunk", s.value("shrunk", Json())},
                                   {"steps", s.value("steps", Json::array()).size()}};
      break;
    }
  }
  j["shrunk"] = shrunk;
  if (options.timing) {
    std::map<std::string, double> stage;
    std::vector<std::pair<double, int>> slow;
    std::map<int, const CaseResult*> by;
    for (const CaseResult& r : results) {
      for (const auto& [k, v] : r.times) stage[k] += v;
      const auto p = r.times.find("process");
      slow.push_back({p != r.times.end() ? p->second : r.times.count("total") ? r.times.at("total") : 0.0, r.index});
      by[r.index] = &r;
    }
    std::sort(slow.begin(), slow.end(), [](auto a, auto b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
    Json jslow = Json::array();
    for (std::size_t k = 0; k < slow.size() && static_cast<int>(k) < options.slowest; ++k)
      jslow.push_back({{"case", slow[k].second}, {"family", by[slow[k].second]->family}, {"seconds", slow[k].first},
                       {"verdict", by[slow[k].second]->passed ? "pass" : by[slow[k].second]->reason}});
    Json share = Json::object();
    const double process = stage.count("process") ? stage["process"] : 0.0;
    for (const auto& [k, v] : stage) share[k] = process > 0 ? v / process : 0.0;
    j["timing"] = {{"seconds", stage}, {"share_of_process", share}, {"mean_process_seconds", all.cases ? process / all.cases : 0.0},
                   {"slowest", jslow}};
    if (all.engine.frames > 0) j["timing"]["engine_ms_per_frame"] = all.engine.engine_ms / all.engine.frames;
  }
  return j;
}

std::string SummaryTable(const Json& s) {
  std::ostringstream o;
  auto pct = [](const Json& t) { return Fixed(100.0 * t.at("accuracy").get<double>(), 1) + "%"; };
  o << "sweep summary: " << s.at("cases").get<int>() << " cases, " << s.at("passed").get<int>() << " passed (" << pct(s) << ")\n\n";
  // The engine's columns: frames scored, PSM %, AOS %, AOS % among the frames with a wrong PSM.
  auto engine = [](const Json& t) -> std::string {
    if (!t.contains("engine")) return "";
    const Json& e = t.at("engine");
    auto p = [](const Json& v) { return v.is_null() ? std::string("   n/a") : Fixed(v.get<double>(), 1) + "%"; };
    char b[96];
    std::snprintf(b, sizeof b, "  %6d  %6s  %6s  %6s", e.at("frames").get<int>(), p(e.at("psm_percent")).c_str(), p(e.at("aos_percent")).c_str(),
                  p(e.at("aos_psm_wrong_percent")).c_str());
    return b;
  };
  const bool with_engine = s.contains("engine");
  o << "family                     cases  passed  accuracy" << (with_engine ? "  frames     PSM     AOS  AOS|PSM wrong" : "") << "\n";
  for (const auto& [name, t] : s.at("families").items()) {
    char line[160];
    std::snprintf(line, sizeof line, "%-26s %6d  %6d  %8s", name.c_str(), t.at("cases").get<int>(), t.at("passed").get<int>(), pct(t).c_str());
    o << line << engine(t) << "\n";
  }
  if (with_engine) {
    char line[160];
    std::snprintf(line, sizeof line, "%-26s %6d  %6d  %8s", "all", s.at("cases").get<int>(), s.at("passed").get<int>(), pct(s).c_str());
    o << line << engine(s) << "\n";
  }
  o << "\nper parameter bin (family / parameter: bin [values] passed/cases (the engine's PSM and AOS %))\n";
  for (const auto& [family, params] : s.at("bins").items())
    for (const auto& [param, arr] : params.items()) {
      o << "  " << family << " / " << param << ":";
      for (const Json& e : arr)
      {
        o << "  " << e.at("bin").get<int>() << " [" << Fixed(e.at("values")[0].get<double>(), 2) << ", " << Fixed(e.at("values")[1].get<double>(), 2)
          << "] " << e.at("passed").get<int>() << "/" << e.at("cases").get<int>();
        if (e.contains("engine") && !e.at("engine").at("psm_percent").is_null())
          o << " (PSM " << Fixed(e.at("engine").at("psm_percent").get<double>(), 0) << "% AOS "
            << Fixed(e.at("engine").at("aos_percent").get<double>(), 0) << "%)";
      }
      o << "\n";
    }
  o << "\nfailures by reason\n";
  if (s.at("failures").empty()) o << "  none\n";
  for (const auto& [reason, f] : s.at("failures").items()) {
    o << "  " << reason << ": " << f.at("count").get<int>() << " (cases";
    for (const Json& c : f.at("cases")) o << " " << c.get<int>();
    o << (f.at("count").get<int>() > 10 ? " ...)\n" : ")\n");
  }
  if (!s.at("shrunk").empty()) {
    o << "\nshrunk failures (nodes/edges/frames: original -> shrunk)\n";
    for (const auto& [name, f] : s.at("shrunk").items()) {
      const Json& a = f.at("original");
      const Json& b = f.at("shrunk");
      if (a.is_null() || b.is_null()) continue;
      o << "  " << name << " " << f.at("reason").get<std::string>() << ": " << a.at("nodes") << "/" << a.at("edges") << "/" << a.at("frames")
        << " -> " << b.at("nodes") << "/" << b.at("edges") << "/" << b.at("frames") << "\n";
    }
  }
  if (s.contains("timing")) {
    const Json& t = s.at("timing");
    o << "\ntime per stage (s, share of the child processes' time)\n";
    for (const auto& [k, v] : t.at("seconds").items())
      o << "  " << k << ": " << Fixed(v.get<double>(), 1) << " (" << Fixed(100.0 * t.at("share_of_process").at(k).get<double>(), 1) << "%)\n";
    if (t.contains("engine_ms_per_frame")) o << "  the engine's Step: " << Fixed(t.at("engine_ms_per_frame").get<double>(), 2) << " ms a frame\n";
    o << "slowest cases\n";
    for (const Json& c : t.at("slowest"))
      o << "  " << CaseName(c.at("case").get<int>()) << " " << c.at("family").get<std::string>() << " " << Fixed(c.at("seconds").get<double>(), 2)
        << " s " << c.at("verdict").get<std::string>() << "\n";
  }
  return o.str();
}

}  // namespace hallway::sweep
