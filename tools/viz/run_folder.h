#pragma once
// A run folder as `hallway viz` and `hallway report` read it: the
// estimates `hallway run` wrote (NNNNNN.json, summary.json naming the
// sequence), the scores `hallway eval` wrote when it has run (score.json),
// and the sequence itself (images, poses, truth). Gives each frame's row of
// three (frame_row.h) with its notes: the verdicts and the scorer's reasons,
// the posterior summary.

#include <filesystem>
#include <optional>
#include <string>

#include "engine/core/json_reader.h"
#include "sim/sequence_reader.h"
#include "tools/viz/frame_row.h"

namespace hallway::viz {

class RunFolder {
 public:
  // `sequence` empty: the one RUN/summary.json names. Throws InputError
  // when the run or its sequence cannot be read.
  static RunFolder Open(const std::filesystem::path& run, const std::filesystem::path& sequence = {});

  const std::filesystem::path& run() const { return run_; }
  const SequenceReader& reader() const { return reader_; }
  // Frames with an estimate (0 .. frames()-1; a run cut short has fewer
  // than the sequence).
  int frames() const { return frames_; }
  // score.json, when `hallway eval` has scored the run.
  const std::optional<Json>& score() const { return score_; }

  // Everything row N shows; throws InputError when the frame is out of
  // range.
  FrameRowInput Row(int frame) const;
  // The lines under a row: "frame N (t s): PSM wrong: reason; ...", "AOS
  // correct" (or why the frame is not scored) and "posterior: H hypotheses,
  // MAP p, alternatives, state; W walls, O opportunities".
  std::vector<std::string> Notes(int frame, const Json& estimate) const;

 private:
  RunFolder(std::filesystem::path run, SequenceReader reader, int frames, std::optional<Json> score)
      : run_(std::move(run)), reader_(std::move(reader)), frames_(frames), score_(std::move(score)) {}
  std::filesystem::path run_;
  SequenceReader reader_;
  int frames_ = 0;
  std::optional<Json> score_;
};

}  // namespace hallway::viz
