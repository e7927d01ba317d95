// `hallway viz RUN --frame N --png FILE`: one row of pictures per frame, as
// in the seed's figures 5 to 8 (tools/viz/frame_row.h): the image with the
// MAP PSM's boundaries (the truth's as thin lines), the PSM on the map over
// the truth in light grey, the AOS at the robot; under it the verdicts with
// the scorer's reasons, the posterior and the legend.
// `hallway viz RUN --video FILE.mp4`: the rows of every frame as a video at
// the sequence's frame rate.
#include <cstdio>
#include <memory>
#include <string>

#include "engine/core/error.h"
#include "sim/png_writer.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/viz/frame_row.h"
#include "tools/viz/run_folder.h"
#include "tools/viz/video.h"

namespace hallway::tools {
namespace {

struct VizArgs {
  std::string run;
  std::string sequence;
  int frame = -1;
  std::string png;
  std::string video;
  double fps = 0.0;
  viz::FrameRowOptions row;
};

int Viz(const VizArgs& a) {
  if (a.video.empty() == a.png.empty()) ThrowInputError("viz", "give either --frame N --png FILE or --video FILE");
  std::string why;
  if (!a.row.IsValid(&why)) ThrowInputError("viz", why);
  const viz::RunFolder run = viz::RunFolder::Open(a.run, a.sequence);
  if (!a.png.empty()) {
    if (a.frame < 0) ThrowInputError("--frame", "required with --png");
    const cv::Mat row = viz::DrawFrameRow(run.Row(a.frame), a.row);
    WriteImage(a.png, row);
    std::printf("wrote %s (%d x %d)\n", a.png.c_str(), row.cols, row.rows);
    return kExitOk;
  }
  const double fps = a.fps > 0 ? a.fps : run.reader().fps() > 0 ? run.reader().fps() : 10.0;
  const int n = run.frames();
  int next_report = 1;
  const viz::VideoInfo info = viz::WriteVideo(
      a.video, n, fps, [&](int i) { return viz::DrawFrameRow(run.Row(i), a.row); },
      [&](int done) {
        if (done * 10 >= next_report * n) {
          std::fprintf(stderr, "hallway viz: %d/%d frames (%.0f%%)\n", done, n, 100.0 * done / n);
          while (done * 10 >= next_report * n) ++next_report;
        }
      });
  std::printf("wrote %s (%d frames, %d x %d, %.3g fps, %s)\n", a.video.c_str(), info.frames, info.size.width, info.size.height, info.fps,
              info.fourcc.c_str());
  return kExitOk;
}

}  // namespace

void AddVizCommand(CLI::App& app) {
  auto args = std::make_shared<VizArgs>();
  CLI::App* cmd = app.add_subcommand("viz", "Draw an engine run: per frame a row of three (image + boundaries, PSM map, AOS), or a video of every row");
  cmd->add_option("run", args->run, "Run folder written by `hallway run` (its score.json, when `hallway eval` has run, gives the verdicts)")->required();
  cmd->add_option("--sequence", args->sequence, "The run's sequence (default: the one in RUN/summary.json)");
  cmd->add_option("--frame", args->frame, "Frame number (with --png)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--png", args->png, "PNG file of the frame's row")->check(NonEmpty());
  cmd->add_option("--video", args->video, "Video of every frame's row (.mp4: H.264, or MPEG-4 where H.264 is missing; .avi: Motion JPEG)")->check(NonEmpty());
  cmd->add_option("--fps", args->fps, "Frame rate of the video (default: the sequence's)")->check(NonNegative());
  cmd->add_option("--height", args->row.height, "Height (pixels) of the panels (0: the image's)")->capture_default_str();
  cmd->add_option("--view-radius", args->row.map_radius, "Half-width (m) of the PSM panel around the robot")->capture_default_str();
  cmd->add_option("--star-radius", args->row.star_radius, "Half-width (m) of the AOS panel around the robot")->capture_default_str();
  cmd->add_flag("!--no-legend", args->row.legend, "Leave the legend out");
  cmd->callback([args] { RunCommand("viz", [&] { return Viz(*args); }); });
}

}  // namespace hallway::tools
