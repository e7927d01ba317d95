// `hallway aos PSM.json --at X,Y,THETA`: the Action Opportunity Star of a
// Psm at a pose, printed as hallway.aos/1 JSON; `--png FILE` also draws the
// map figure (docs/aos.md) with its legend beneath.
#include <cstdio>
#include <filesystem>
#include <memory>

#include <opencv2/core.hpp>

#include "engine/aos/extract_aos.h"
#include "engine/core/error.h"
#include "engine/model/model_json.h"
#include "engine/viz/map_figure.h"
#include "sim/png_writer.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace hallway::tools {
namespace {

struct AosArgs {
  std::string psm_file;
  std::string at;
  std::string png;
  AosOptions options;
  double view_radius = 0.0;
};

// The options of AosOptions that have a flag.
struct FlagField {
  const char* flag;
  double AosOptions::*field;
};
constexpr FlagField kFlagFields[] = {{"--field-radius", &AosOptions::field_radius},
                                     {"--robot-width", &AosOptions::robot_width},
                                     {"--path-threshold", &AosOptions::path_similarity_threshold}};

int RunAos(const AosArgs& args) {
  if (args.at.empty()) ThrowInputError("--at", "required (X,Y,THETA)");
  const Pose2 robot = ParsePose(args.at, "--at");
  // Each option a flag sets is checked on its own (AosOptions::IsValid with
  // every other field at its default), so the error names the flag.
  for (const FlagField& f : kFlagFields) {
    AosOptions one;
    one.*f.field = args.options.*f.field;
    std::string why;
    if (!one.IsValid(&why)) ThrowInputError(f.flag, why + " (got " + FormatNumber(one.*f.field) + ")");
  }
  const Psm psm = ReadPsmFile(args.psm_file);
  const Aos aos = ExtractAos(psm, robot, args.options);
  if (!args.png.empty()) {
    MapFigureOptions fig;
    fig.field_radius = args.options.field_radius;
    fig.view_radius = args.view_radius;
    fig.avoid_overlaps = true;  // a crowded star keeps its labels apart
    const cv::Mat map = DrawMapFigure(psm, &aos, &robot, fig);
    cv::Mat with_legend;
    cv::vconcat(map, DrawMapLegend(map.cols, fig.font_scale), with_legend);
    WriteImage(args.png, with_legend);
  }
  std::fputs(DumpJson(ToJson(aos)).c_str(), stdout);
  return kExitOk;
}

}  // namespace

void AddAosCommand(CLI::App& app) {
  auto args = std::make_shared<AosArgs>();
  CLI::App* cmd = app.add_subcommand("aos", "The Action Opportunity Star of a PSM at a pose (JSON on stdout)");
  cmd->add_option("psm", args->psm_file, "PSM file (hallway.psm/1 JSON)")->required();
  cmd->add_option("--at", args->at, "Robot pose X,Y,THETA (metres, radians; or THETAdeg)")->required();
  cmd->add_option("--png", args->png, "Also draw the map figure to this PNG file")->check(NonEmpty());
  cmd->add_option("--view-radius", args->view_radius, "Figure: show only this half-width (m) around the robot (0: all)")
      ->check(NonNegative());
  cmd->add_option("--field-radius", args->options.field_radius, "Radius (m) of the field of interest")->capture_default_str();
  cmd->add_option("--robot-width", args->options.robot_width, "Robot width (m): narrower gateways are dropped")->capture_default_str();
  cmd->add_option("--path-threshold", args->options.path_similarity_threshold, "Eq. 6 similarity needed to share a path")
      ->capture_default_str();
  cmd->callback([args] { RunCommand("aos", [&]() -> int { return RunAos(*args); }); });
}

}  // namespace hallway::tools
