#pragma once
// SequenceRequest as JSON: every option that shapes a sequence, so the
// manifest's "parameters" reproduce a run when read back:
//   {"route", "seed", "backend", "render", "trajectory", "rig", "noise",
//    "truth", "png_compression", "write_float_depth", "queue_frames", "progress"}
// (each section through its struct's own JSON: renderer/render_options_json.h,
// sim/trajectory_options_json.h, the camera.json form of sim/sequence_format.h,
// sim/noise_options_json.h, sim/frame_truth_options_json.h).

#include "engine/core/json_reader.h"
#include "sim/sequence_request.h"

namespace hallway {

Json ToJson(const SequenceRequest& request);
// Fields left out keep their value in `defaults`; unknown keys, wrong types
// and an invalid request are refused with an InputError naming the field.
SequenceRequest SequenceRequestFromJson(const JsonReader& reader, SequenceRequest defaults = {});

}  // namespace hallway
