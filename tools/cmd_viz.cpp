// `hallway viz RUN --frame N --png FILE`: one row of pictures per frame, as
// in the seed's figures 5 to 8: the frame's image with the MAP PSM's
// ground-wall boundaries projected into it (each wall in its own colour, the
// truth's as thin white lines where the sequence has truth), the estimated
// PSM with its AOS at the robot on the map, and the truth's beside it.
#include <cstdio>
#include <memory>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/estimator/estimate_json.h"
#include "engine/geometry/back_projection.h"
#include "engine/viz/map_figure.h"
#include "sim/png_writer.h"
#include "sim/sequence_format.h"
#include "sim/sequence_reader.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace hallway::tools {
namespace {

struct VizArgs {
  std::string run;
  std::string sequence;
  int frame = 0;
  std::string png;
  double view_radius = 8.0;
};

cv::Scalar WallColour(int id) {
  static const cv::Scalar kPalette[] = {{230, 25, 75},  {60, 180, 75},  {255, 225, 25}, {0, 130, 200},  {245, 130, 48}, {145, 30, 180},
                                        {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {250, 190, 212}, {0, 128, 128}, {220, 190, 255}};
  return kPalette[static_cast<std::size_t>(id) % (sizeof kPalette / sizeof kPalette[0])];
}

void DrawBoundaries(cv::Mat* image, const Psm& psm, const PinholeIntrinsics& K, const Isometry3& T_world_camera, bool truth) {
  const Isometry3 T_camera_world = T_world_camera.inverse();
  const double sx = image->cols / static_cast<double>(K.width);
  for (const Wall& w : psm.walls) {
    for (const WallSegment& s : w.segments) {
      std::vector<cv::Point> pts;
      const int n = 64;
      for (int k = 0; k <= n; ++k) {
        const Vec2 p = s.first.p + (s.second.p - s.first.p) * (static_cast<double>(k) / n);
        if (auto uv = ProjectWorld(K, T_camera_world, Vec3(p.x(), p.y(), 0.0)))
          pts.emplace_back(static_cast<int>(uv->x() * sx), static_cast<int>(uv->y() * sx));
        else if (pts.size() > 1) {
          cv::polylines(*image, pts, false, truth ? cv::Scalar(255, 255, 255) : WallColour(w.id), truth ? 1 : 3, cv::LINE_AA);
          pts.clear();
        }
      }
      if (pts.size() > 1) {
        cv::polylines(*image, pts, false, truth ? cv::Scalar(255, 255, 255) : WallColour(w.id), truth ? 1 : 3, cv::LINE_AA);
        if (!truth) cv::putText(*image, std::to_string(w.id), pts[pts.size() / 2] + cv::Point(0, -6), cv::FONT_HERSHEY_SIMPLEX, 0.5, WallColour(w.id), 1, cv::LINE_AA);
      }
    }
  }
}

cv::Mat FitHeight(const cv::Mat& m, int height) {
  cv::Mat out;
  cv::resize(m, out, cv::Size(std::max(1, m.cols * height / std::max(1, m.rows)), height), 0, 0, cv::INTER_AREA);
  return out;
}

int Viz(const VizArgs& a) {
  const std::filesystem::path run = a.run;
  std::string sequence = a.sequence;
  if (sequence.empty()) {
    const Json summary = ReadJsonFile(run / "summary.json");
    sequence = WithFileContext(run / "summary.json", [&] { return JsonReader(summary, "").At("sequence").String(); });
  }
  const SequenceReader reader = SequenceReader::Open(sequence);
  if (a.frame < 0 || a.frame >= reader.size())
    ThrowInputError("--frame", std::to_string(a.frame) + " is out of range (the sequence has frames 0 to " + std::to_string(reader.size() - 1) + ")");
  const EstimateModels est = ReadEstimateFile(run / (FrameStem(a.frame) + ".json"));
  const std::optional<FrameTruth> truth = reader.ReadTruth(a.frame);
  const PinholeIntrinsics& K = reader.rig().intrinsics;
  cv::Mat image = reader.ReadRgb(a.frame);
  if (image.cols < 640) cv::resize(image, image, cv::Size(), 2.0, 2.0, cv::INTER_LINEAR);
  if (truth) DrawBoundaries(&image, truth->psm, K, reader.CameraPose(a.frame), true);
  DrawBoundaries(&image, est.psm, K, reader.CameraPose(a.frame), false);
  const Pose2 robot = reader.RobotPose(a.frame);
  MapFigureOptions mo;
  mo.view_radius = a.view_radius;
  mo.max_size = 800;
  std::vector<cv::Mat> row{image, FitHeight(DrawMapFigure(est.psm, &est.aos, &robot, mo), image.rows)};
  if (truth) row.push_back(FitHeight(DrawMapFigure(truth->psm, &truth->aos, &robot, mo), image.rows));
  cv::Mat out;
  cv::hconcat(row, out);
  WriteImage(a.png, out);
  std::printf("wrote %s (%d x %d)\n", a.png.c_str(), out.cols, out.rows);
  return kExitOk;
}

}  // namespace

void AddVizCommand(CLI::App& app) {
  auto args = std::make_shared<VizArgs>();
  CLI::App* cmd = app.add_subcommand("viz", "Draw a frame of an engine run: image with boundaries, estimated PSM + AOS, truth");
  cmd->add_option("run", args->run, "Run folder written by `hallway run`")->required();
  cmd->add_option("--sequence", args->sequence, "The run's sequence (default: the one in RUN/summary.json)");
  cmd->add_option("--frame", args->frame, "Frame number")->required();
  cmd->add_option("--png", args->png, "PNG file to write")->required()->check(NonEmpty());
  cmd->add_option("--view-radius", args->view_radius, "Half-width (m) of the map panels around the robot")->capture_default_str()->check(NonNegative());
  cmd->callback([args] { RunCommand("viz", [&] { return Viz(*args); }); });
}

}  // namespace hallway::tools
