// `hallway report (EVAL_DIR | SWEEP_DIR)... --out DIR`: one static HTML page
// of scored runs and sweeps (tools/viz/report.h): DIR/index.html with its
// Chart.js and the gallery's rows of three beside it.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/viz/report.h"

namespace hallway::tools {
namespace {

struct ReportArgs {
  std::vector<std::string> inputs;
  std::string out;
  bool quiet = false;
  viz::ReportOptions options;
  std::string chart_js;
};

int Report(ReportArgs a) {
  std::vector<std::filesystem::path> dirs(a.inputs.begin(), a.inputs.end());
  if (!a.chart_js.empty()) a.options.chart_js = a.chart_js;
  if (!a.quiet) a.options.progress = [](const std::string& line) { std::fprintf(stderr, "hallway report: %s\n", line.c_str()); };
  const viz::ReportResult r = viz::WriteReport(viz::FindReportInputs(dirs), a.out, a.options);
  std::printf("report: %s (%d run(s), %d frames, %d sweep(s), %d gallery frames)\n", r.page.string().c_str(), r.runs, r.frames, r.sweeps, r.gallery);
  return kExitOk;
}

}  // namespace

void AddReportCommand(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "One static HTML page of scored runs (EVAL_DIR) and sweeps (SWEEP_DIR): headline, charts, timelines, worst frames");
  cmd->add_option("inputs", args->inputs,
                  "EVAL_DIR (a run folder scored by `hallway eval`: score.json + summary.json), SWEEP_DIR (results.jsonl), or a folder holding them")
      ->required();
  cmd->add_option("--out", args->out, "Folder to write index.html, chart.min.js, frames/ and report.json into")->required();
  cmd->add_option("--gallery", args->options.gallery, "Worst frames shown with their rows of three")->check(CLI::Range(0, 1000))->capture_default_str();
  cmd->add_option("--height", args->options.row_height, "Height (pixels) of the gallery's panels (0: the image's)")->capture_default_str();
  cmd->add_option("--title", args->options.title, "The page's title")->capture_default_str();
  cmd->add_option("--chart-js", args->chart_js, "Chart.js to copy beside the page (default: Debian's libjs-chart.js, " + viz::DefaultChartJs().string() + ")");
  cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
  cmd->callback([args] { RunCommand("report", [&] { return Report(*args); }); });
}

}  // namespace hallway::tools
