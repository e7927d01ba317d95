// `hallway aos PSM.json --at X,Y,THETA`: the Action Opportunity Star of a
// Psm at a pose, printed as hallway.aos/1 JSON; `--png FILE` also draws the
// map figure (docs/aos.md).
#include <cstdio>
#include <filesystem>
#include <memory>

#include <opencv2/imgcodecs.hpp>

#include "engine/aos/extract_aos.h"
#include "engine/core/error.h"
#include "engine/model/model_json.h"
#include "engine/viz/map_figure.h"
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

int RunAos(const AosArgs& args) {
  if (args.at.empty()) ThrowInputError("--at", "required (X,Y,THETA)");
  const Pose2 robot = ParsePose(args.at, "--at");
  std::string why;
  if (!args.options.IsValid(&why)) {
    // Name the flag when the option has one.
    const std::string field = why.substr(0, why.find(':'));
    const std::string flag = field == "field_radius"                ? "--field-radius"
                             : field == "robot_width"               ? "--robot-width"
                             : field == "path_similarity_threshold" ? "--path-threshold"
                                                                    : field;
    ThrowInputError(flag, why.substr(why.find(':') + 2));
  }
  const Psm psm = ReadPsmFile(args.psm_file);
  const Aos aos = ExtractAos(psm, robot, args.options);
  if (!args.png.empty()) {
    MapFigureOptions fig;
    fig.field_radius = args.options.field_radius;
    fig.view_radius = args.view_radius;
    const cv::Mat img = DrawMapFigure(psm, &aos, &robot, fig);
    bool ok = false;
    try {
      ok = cv::imwrite(args.png, img);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (!ok) ThrowInputError(args.png, "cannot write the PNG (check the directory and the .png extension)");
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
  cmd->add_option("--png", args->png, "Also draw the map figure to this PNG file");
  cmd->add_option("--view-radius", args->view_radius, "Figure: show only this half-width (m) around the robot (0: all)")
      ->check(NonNegative());
  cmd->add_option("--field-radius", args->options.field_radius, "Radius (m) of the field of interest")->capture_default_str();
  cmd->add_option("--robot-width", args->options.robot_width, "Robot width (m): narrower gateways are dropped")->capture_default_str();
  cmd->add_option("--path-threshold", args->options.path_similarity_threshold, "Eq. 6 similarity needed to share a path")
      ->capture_default_str();
  cmd->callback([args] { RunCommand("aos", [&]() -> int { return RunAos(*args); }); });
}

}  // namespace hallway::tools
