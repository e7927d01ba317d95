#include "sim/sequence_request_json.h"

#include <algorithm>
#include <cstdint>

#include "renderer/render_options_json.h"
#include "sim/frame_truth_options_json.h"
#include "sim/noise_options_json.h"
#include "sim/sequence_format.h"
#include "sim/trajectory_options_json.h"

namespace hallway {

Json ToJson(const SequenceRequest& r) {
  return {{"route", r.route},
          {"seed", r.seed},
          {"backend", ToString(r.backend)},
          {"render", ToJson(r.render)},
          {"trajectory", ToJson(r.trajectory)},
          {"rig", CameraJson(r.rig)},
          {"noise", ToJson(r.noise)},
          {"truth", ToJson(r.truth)},
          {"png_compression", r.png_compression},
          {"write_float_depth", r.write_float_depth},
          {"queue_frames", r.queue_frames},
          {"progress", r.progress}};
}

SequenceRequest SequenceRequestFromJson(const JsonReader& reader, SequenceRequest r) {
  reader.AllowOnly({"route", "seed", "backend", "render", "trajectory", "rig", "noise", "truth", "png_compression", "write_float_depth",
                    "queue_frames", "progress"});
  if (auto v = reader.Find("route")) r.route = v->String();
  if (auto v = reader.Find("seed")) r.seed = v->UInt();
  if (auto v = reader.Find("backend")) {
    const auto b = BackendFromString(v->String());
    if (!b) v->Fail("must be embree or osmesa (got \"" + v->String() + "\")");
    r.backend = *b;
  }
  if (auto v = reader.Find("render")) r.render = RenderOptionsFromJson(*v, r.render);
  if (auto v = reader.Find("trajectory")) r.trajectory = TrajectoryOptionsFromJson(*v, r.trajectory);
  if (auto v = reader.Find("rig")) r.rig = CameraRigFromJson(*v);
  if (auto v = reader.Find("noise")) r.noise = NoiseOptionsFromJson(*v, r.noise);
  if (auto v = reader.Find("truth")) r.truth = FrameTruthOptionsFromJson(*v, r.truth);
  // Whole numbers (IsValid checks their range).
  auto whole = [](const JsonReader& v) { return static_cast<int>(std::clamp<std::int64_t>(v.Int(), -1, 1 << 20)); };
  if (auto v = reader.Find("png_compression")) r.png_compression = whole(*v);
  if (auto v = reader.Find("write_float_depth")) r.write_float_depth = v->Bool();
  if (auto v = reader.Find("queue_frames")) r.queue_frames = whole(*v);
  if (auto v = reader.Find("progress")) r.progress = v->Bool();
  std::string why;
  if (!r.IsValid(&why)) reader.Fail(why);
  return r;
}

}  // namespace hallway
