#pragma once
// `hallway report`: one static HTML page (no server, no network) of any
// number of scored runs and sweeps (report_data.h says what they are):
// the headline table beside the seed's figures, accuracy per world or
// family and per bin, a timeline of each sequence's verdicts with the
// reasons, histograms of the errors, the engine's stage times, a gallery of
// the worst frames (their rows of three, frame_row.h, as PNGs beside the
// page) and a sweep's shrunk failures. The charts are Chart.js (Debian's
// libjs-chart.js), copied beside the page.
//
//   DIR/index.html  DIR/chart.min.js  DIR/frames/<run>-NNNNNN.png  DIR/report.json (the page's data)

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tools/viz/report_data.h"

namespace hallway::viz {

struct ReportOptions {
  // Frames in the gallery (the worst, PickWorstFrames).
  int gallery = 6;
  // Height of the gallery's rows (0: the sequences' image height).
  int row_height = 0;
  // Chart.js to copy beside the page (empty: DefaultChartJs()).
  std::filesystem::path chart_js;
  std::string title = "hallway report";
  // Called with a line for people as each part is done (may be empty).
  std::function<void(const std::string&)> progress;
  bool IsValid(std::string* why) const;
};

// The Chart.js file of Debian's libjs-chart.js, as configured at build time.
std::filesystem::path DefaultChartJs();

struct ReportResult {
  std::filesystem::path page;
  int runs = 0, sweeps = 0, frames = 0, gallery = 0;
};

// Throws InputError for unreadable inputs or a missing chart library,
// OutputError when DIR or a file in it cannot be written.
ReportResult WriteReport(const std::vector<ReportInput>& inputs, const std::filesystem::path& out, const ReportOptions& options = {});

}  // namespace hallway::viz
