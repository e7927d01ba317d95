#include "tools/viz/run_folder.h"

#include <cstdio>

#include "engine/core/error.h"
#include "engine/estimator/estimate_json.h"
#include "sim/sequence_format.h"

namespace hallway::viz {

RunFolder RunFolder::Open(const std::filesystem::path& run, const std::filesystem::path& sequence) {
  std::filesystem::path seq = sequence;
  if (seq.empty()) {
    const Json summary = ReadJsonFile(run / "summary.json");
    seq = WithFileContext(run / "summary.json", [&] { return JsonReader(summary, "").At("sequence").String(); });
  }
  SequenceReader reader = SequenceReader::Open(seq);
  int frames = 0;
  while (frames < reader.size() && std::filesystem::exists(run / (FrameStem(frames) + ".json"))) ++frames;
  if (frames == 0) ThrowInputError(run.string(), "holds no estimate (000000.json)");
  std::optional<Json> score;
  if (std::filesystem::exists(run / "score.json")) score = ReadJsonFile(run / "score.json");
  return RunFolder(run, std::move(reader), frames, std::move(score));
}

namespace {

std::string Verdict(const Json& part, const char* name) {
  std::string s = std::string(name) + (part.value("correct", false) ? " correct" : " wrong");
  const Json reasons = part.value("reasons", Json::array());
  for (std::size_t i = 0; i < reasons.size(); ++i) s += (i == 0 ? ": " : "; ") + reasons[i].get<std::string>();
  return s;
}

}  // namespace

std::vector<std::string> RunFolder::Notes(int frame, const Json& estimate) const {
  char head[96];
  std::snprintf(head, sizeof head, "frame %d (%.1f s): ", frame, reader_.Time(frame));
  std::vector<std::string> lines;
  const Json* scored = nullptr;
  if (score_ && score_->contains("frames"))
    for (const Json& f : score_->at("frames"))
      if (f.value("frame", -1) == frame) scored = &f;
  if (scored) lines = {head + Verdict(scored->at("psm"), "PSM"), Verdict(scored->at("aos"), "AOS")};
  else lines = {std::string(head) + (reader_.is_hallway_format() ? "not scored (run `hallway eval SEQ RUN`)" : "no truth to score against")};
  const Json post = estimate.value("posterior", Json::object());
  char line[256];
  std::snprintf(line, sizeof line, "posterior: %d hypotheses, MAP p = %.2f, %d alternatives, state %s; %zu walls, %zu opportunities",
                post.value("hypotheses", 0), post.value("map_probability", 0.0), post.value("alternatives", 0),
                estimate.value("state", std::string("?")).c_str(), estimate.at("psm").value("walls", Json::array()).size(),
                estimate.at("aos").value("opportunities", Json::array()).size());
  lines.push_back(line);
  return lines;
}

FrameRowInput RunFolder::Row(int frame) const {
  if (frame < 0 || frame >= frames_)
    ThrowInputError("--frame", std::to_string(frame) + " is out of range (the run has frames 0 to " + std::to_string(frames_ - 1) + ")");
  const std::filesystem::path file = run_ / (FrameStem(frame) + ".json");
  const Json doc = ReadJsonFile(file);
  const EstimateModels est = WithFileContext(file, [&] { return EstimateModelsFromJson(JsonReader(doc, "")); });
  FrameRowInput in;
  in.image = reader_.ReadRgb(frame);
  in.K = reader_.rig().intrinsics;
  in.T_world_camera = reader_.CameraPose(frame);
  in.robot = reader_.RobotPose(frame);
  in.psm = est.psm;
  in.aos = est.aos;
  if (reader_.is_hallway_format())
    if (std::optional<FrameTruth> truth = reader_.ReadTruth(frame)) in.truth = truth->psm;
  in.notes = Notes(frame, doc);
  return in;
}

}  // namespace hallway::viz
