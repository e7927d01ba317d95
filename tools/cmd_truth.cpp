// `hallway truth SEQ --frame N [--png FILE] [--json]`: the per-frame truth
// of a sequence (truth/NNNNNN.json): a one-line summary on stdout, the
// truth Psm and Aos drawn at the robot's pose in the map-figure style of the
// AOS issue (--png), or the truth document itself (--json).
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "engine/core/error.h"
#include "engine/viz/map_figure.h"
#include "sim/png_writer.h"
#include "sim/sequence_reader.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace hallway::tools {
namespace {

struct TruthArgs {
  std::string sequence;
  int frame = 0;
  std::string png;
  bool json = false;
  double view_radius = 0.0;
};

int Run(const TruthArgs& a) {
  const SequenceReader reader = SequenceReader::Open(a.sequence);
  if (!reader.is_hallway_format()) ThrowInputError(a.sequence, "not a hallway sequence (no manifest.json): it holds no truth");
  if (a.frame < 0 || a.frame >= reader.size())
    ThrowInputError("--frame", std::to_string(a.frame) + " is out of range (the sequence has frames 0 to " + std::to_string(reader.size() - 1) + ")");
  const std::optional<FrameTruth> truth = reader.ReadTruth(a.frame);
  if (!truth) ThrowInputError(reader.TruthFile(a.frame).string(), "missing (the frame's truth file)");
  const Pose2 robot = reader.RobotPose(a.frame);
  if (a.json) {
    std::printf("%s", DumpJson(ToJson(*truth)).c_str());
  } else {
    std::map<EndpointType, int> ends;
    for (const Wall& w : truth->psm.walls)
      for (const WallSegment& s : w.segments) ++ends[s.first.type], ++ends[s.second.type];
    std::string ops;
    for (const Opportunity& o : truth->aos.opportunities)
      ops += std::string(ops.empty() ? "" : ", ") + std::to_string(o.path) + ToString(o.direction) + " " + ToString(o.type);
    std::printf("frame %d at (%.2f, %.2f, %.2f): %zu walls, %zu segments (%d dihedral, %d occluding, %d indefinite ends); AOS %s with %zu opportunities [%s]\n",
                a.frame, robot.x, robot.y, robot.theta, truth->psm.walls.size(), truth->psm.SegmentCount(), ends[EndpointType::kDihedral],
                ends[EndpointType::kOccluding], ends[EndpointType::kIndefinite], truth->aos.AtPlace() ? "at a place" : "on a path",
                truth->aos.opportunities.size(), ops.c_str());
  }
  if (!a.png.empty()) {
    MapFigureOptions options;
    options.view_radius = a.view_radius;
    const cv::Mat figure = DrawMapFigure(truth->psm, &truth->aos, &robot, options);
    WriteImage(a.png, figure);
    if (!a.json) std::printf("wrote %s (%d x %d)\n", a.png.c_str(), figure.cols, figure.rows);
  }
  return kExitOk;
}

}  // namespace

void AddTruthCommand(CLI::App& app) {
  auto args = std::make_shared<TruthArgs>();
  CLI::App* cmd = app.add_subcommand("truth", "Show the truth (knowledge PSM, AOS at the true pose) of one frame of a sequence");
  cmd->add_option("sequence", args->sequence, "Sequence directory (written by hallway render --route)")->required();
  cmd->add_option("--frame", args->frame, "Frame number (0-based)")->required();
  cmd->add_option("--png", args->png, "Draw the truth PSM and AOS at the robot's pose into this PNG")->check(NonEmpty());
  cmd->add_flag("--json", args->json, "Print the frame's hallway.truth/1 document instead of the summary");
  cmd->add_option("--view-radius", args->view_radius, "With --png: show only this half-width (m) around the robot (0: everything)")
      ->check(NonNegative());
  cmd->callback([args] { RunCommand("truth", [&] { return Run(*args); }); });
}

}  // namespace hallway::tools
