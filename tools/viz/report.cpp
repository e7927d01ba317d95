#include "tools/viz/report.h"

#include <cstdio>
#include <fstream>

#include "engine/core/error.h"
#include "sim/png_writer.h"
#include "sim/sequence_format.h"
#include "tools/viz/frame_row.h"
#include "tools/viz/run_folder.h"

namespace hallway::viz {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPage =
#include "report_page.inc"
    ;

std::string Escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string Pct(const Json& x) {
  if (!x.is_number()) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f%%", 100.0 * x.get<double>());
  return b;
}

// json[key] printed with `format` times `scale`; "-" when missing or null (a median of no values).
std::string Num(const Json& json, const char* key, const char* format, double scale = 1.0) {
  if (!json.contains(key) || !json.at(key).is_number()) return "-";
  char b[32];
  std::snprintf(b, sizeof b, format, json.at(key).get<double>() * scale);
  return b;
}

std::string HeadlineTable(const Json& data) {
  std::string h =
      "<table id=\"headline\"><tr><th class=\"l\">what</th><th>frames</th><th>PSM correct</th><th>AOS correct</th><th>AOS correct when the "
      "PSM is wrong</th><th>median angle error</th><th>median offset error</th><th>median endpoint error</th><th>engine ms a frame</th></tr>\n";
  h += "<tr class=\"seed\"><td class=\"l\">the seed (Tsai, Johnson, Kuipers)</td><td>-</td><td>92.18%</td><td>-</td><td>73.72%</td><td>-</td><td>-</td><td>-</td><td>-</td></tr>\n";
  const Json& p = data.at("pooled");
  if (!data.at("runs").empty())
    h += "<tr class=\"all\"><td class=\"l\">all runs</td><td>" + std::to_string(p.at("frames").get<int>()) + "</td><td>" + Pct(p.at("psm_correct")) +
         "</td><td>" + Pct(p.at("aos_correct")) + "</td><td>" + Pct(p.at("aos_correct_when_psm_wrong")) + "</td><td></td><td></td><td></td><td></td></tr>\n";
  for (const Json& r : data.at("runs")) {
    const Json& hl = r.at("headline");
    h += "<tr><td class=\"l\">" + Escape(r.at("name").get<std::string>()) + "</td><td>" + std::to_string(r.at("frames").get<int>()) + "</td><td>" +
         Pct(hl.value("psm_correct", Json())) + "</td><td>" + Pct(hl.value("aos_correct", Json())) + "</td><td>" +
         Pct(hl.value("aos_correct_when_psm_wrong", Json())) + "</td><td>" + Num(hl, "median_angle_error", "%.2f deg", 180.0 / 3.14159265358979323846) +
         "</td><td>" + Num(hl, "median_offset_error", "%.3f m") + "</td><td>" + Num(hl, "median_endpoint_error", "%.3f m") + "</td><td>" +
         Num(r, "engine_ms_per_frame", "%.1f") + "</td></tr>\n";
  }
  for (const Json& s : data.at("sweeps")) {
    const Json& sum = s.at("summary");
    h += "<tr><td class=\"l\">sweep " + Escape(s.at("name").get<std::string>()) + ": " + std::to_string(sum.at("cases").get<int>()) +
         " cases, checks passed</td><td>-</td><td colspan=\"7\" class=\"l\">" + Pct(sum.at("accuracy")) + " (" + std::to_string(sum.at("passed").get<int>()) +
         " of " + std::to_string(sum.at("cases").get<int>()) + ")</td></tr>\n";
    // The engine's accuracy over the sweep's frames, when its stage ran.
    if (const auto e = sum.find("engine"); e != sum.end() && e->value("frames", 0) > 0) {
      const auto fraction = [&](const char* key) {  // the summary's percent (null: no frames) as Pct's fraction
        const Json& v = e->at(key);
        return v.is_number() ? Json(v.get<double>() / 100.0) : Json();
      };
      h += "<tr><td class=\"l\">sweep " + Escape(s.at("name").get<std::string>()) + ": the engine</td><td>" +
           std::to_string(e->at("frames").get<int>()) + "</td><td>" + Pct(fraction("psm_percent")) + "</td><td>" + Pct(fraction("aos_percent")) +
           "</td><td>" + Pct(fraction("aos_psm_wrong_percent")) + "</td><td colspan=\"4\">-</td></tr>\n";
    }
  }
  return h + "</table>\n";
}

std::string SweepTables(const Json& data) {
  std::string h;
  for (const Json& s : data.at("sweeps")) {
    const Json& sum = s.at("summary");
    h += "<h2>Sweep " + Escape(s.at("name").get<std::string>()) + ": failures</h2>\n";
    if (sum.at("failures").empty()) h += "<p>No case failed.</p>\n";
    else {
      h += "<table class=\"failures\"><tr><th class=\"l\">reason</th><th>cases</th><th class=\"l\">first cases</th></tr>\n";
      for (const auto& [reason, f] : sum.at("failures").items()) {
        std::string cases;
        for (const Json& c : f.at("cases")) cases += (cases.empty() ? "" : ", ") + std::to_string(c.get<int>());
        h += "<tr><td class=\"l\">" + Escape(reason) + "</td><td>" + std::to_string(f.at("count").get<int>()) + "</td><td class=\"l\">" + cases + "</td></tr>\n";
      }
      h += "</table>\n";
    }
    if (!sum.at("shrunk").empty()) {
      h += "<h3>Shrunk failures</h3>\n<table class=\"shrunk\"><tr><th class=\"l\">case</th><th class=\"l\">reason</th><th>original nodes/edges/frames</th>"
           "<th>shrunk nodes/edges/frames</th><th class=\"l\">folder and replay</th></tr>\n";
      auto sizes = [](const Json& z) {
        if (!z.is_object()) return std::string("-");
        return std::to_string(z.value("nodes", 0)) + "/" + std::to_string(z.value("edges", 0)) + "/" + std::to_string(z.value("frames", 0));
      };
      for (const auto& [name, f] : sum.at("shrunk").items())
        h += "<tr><td class=\"l\">" + Escape(name) + "</td><td class=\"l\">" + Escape(f.value("reason", "")) + "</td><td>" + sizes(f.value("original", Json())) +
             "</td><td>" + sizes(f.value("shrunk", Json())) + "</td><td class=\"l\"><code>" + Escape(f.value("folder", "")) + "</code><br><code>" +
             Escape(f.value("replay", "")) + "</code></td></tr>\n";
      h += "</table>\n";
    }
  }
  return h;
}

std::string GalleryHtml(const Json& gallery) {
  if (gallery.empty()) return "<p>No frame was wrong (or no run was given).</p>\n";
  std::string h = "<div class=\"gallery\">\n";
  for (const Json& g : gallery) {
    h += "<figure><img src=\"" + Escape(g.at("png").get<std::string>()) + "\" alt=\"" + Escape(g.at("run").get<std::string>()) + " frame " +
         std::to_string(g.at("frame").get<int>()) + "\"><figcaption><b>" + Escape(g.at("run").get<std::string>()) + ", frame " +
         std::to_string(g.at("frame").get<int>()) + "</b>: " + Escape(g.at("reasons").get<std::string>()) + "</figcaption></figure>\n";
  }
  return h + "</div>\n";
}

void Replace(std::string& s, const std::string& key, const std::string& value) {
  const std::size_t at = s.find(key);
  HALLWAY_CHECK(at != std::string::npos) << "the page template lacks " << key;
  s.replace(at, key.size(), value);
}

void WriteText(const fs::path& file, const std::string& text) {
  std::ofstream o(file, std::ios::binary);
  o << text;
  if (!o) ThrowOutputError(file, "cannot write: " + LastOsReason());
}

}  // namespace

bool ReportOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (gallery < 0 || gallery > 1000) return fail("gallery: must be in [0, 1000]");
  if (row_height != 0 && (row_height < 64 || row_height > 4096)) return fail("row_height: must be 0 or in [64, 4096]");
  return true;
}

fs::path DefaultChartJs() { return HALLWAY_CHART_JS; }

ReportResult WriteReport(const std::vector<ReportInput>& inputs, const fs::path& out, const ReportOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) ThrowInputError("report options", why);
  const fs::path chart_js = o.chart_js.empty() ? DefaultChartJs() : o.chart_js;
  if (!fs::is_regular_file(chart_js))
    ThrowInputError(chart_js.string(), "not found: the report's charts need Chart.js (Debian's libjs-chart.js; or pass --chart-js FILE)");
  auto say = [&](const std::string& line) {
    if (o.progress) o.progress(line);
  };
  std::vector<Json> runs, sweeps;
  for (const ReportInput& in : inputs) {
    try {
      if (in.kind == ReportInputKind::kEval) runs.push_back(EvalRunData(in));
      else sweeps.push_back(SweepData(in));
    } catch (const Json::exception& e) {  // a field of the wrong type in a file the writers did not write
      ThrowInputError(in.dir.string(), std::string("unexpected contents: ") + e.what());
    }
  }
  Json data = ReportData(runs, sweeps);
  say("read " + std::to_string(runs.size()) + " run(s) and " + std::to_string(sweeps.size()) + " sweep(s)");

  CreateDirectories(out / "frames");
  std::error_code copy_error;
  fs::copy_file(chart_js, out / "chart.min.js", fs::copy_options::overwrite_existing, copy_error);
  if (copy_error) ThrowOutputError(out / "chart.min.js", "cannot copy " + chart_js.string() + ": " + copy_error.message());
  ReportResult result;
  Json gallery = Json::array();
  FrameRowOptions row;
  row.height = o.row_height;
  for (const GalleryPick& pick : PickWorstFrames(runs, o.gallery)) {
    const Json& run = runs[static_cast<std::size_t>(pick.run)];
    const RunFolder folder = RunFolder::Open(run.at("dir").get<std::string>());
    const std::string png = "frames/" + run.at("name").get<std::string>() + "-" + FrameStem(pick.frame) + ".png";
    WriteImage(out / png, DrawFrameRow(folder.Row(pick.frame), row));
    gallery.push_back({{"run", run.at("name")}, {"frame", pick.frame}, {"png", png}, {"reasons", run.at("reasons")[static_cast<std::size_t>(pick.frame)]}});
    say("gallery: " + png);
  }
  data["gallery"] = gallery;

  std::string page = kPage;
  std::string json = data.dump();
  // Inside <script>, "</" would end it.
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.replace(at, 2, "<\\/");
  for (int k = 0; k < 2; ++k) Replace(page, "@TITLE@", Escape(o.title));
  Replace(page, "@HEADLINE@", HeadlineTable(data));
  Replace(page, "@SWEEPS@", SweepTables(data));
  Replace(page, "@GALLERY@", GalleryHtml(gallery));
  Replace(page, "@DATA@", json);
  result.page = out / "index.html";
  WriteText(result.page, page);
  WriteJsonFile(out / "report.json", data);
  result.runs = static_cast<int>(runs.size());
  result.sweeps = static_cast<int>(sweeps.size());
  result.frames = data.at("pooled").at("frames").get<int>();
  result.gallery = static_cast<int>(gallery.size());
  return result;
}

}  // namespace hallway::viz
