#pragma once
// Writing a whole sequence directory (docs/sequence-format.md): a route over
// the world's layout graph, rendered frame by frame with exact poses and the
// per-frame truth of what has been observed so far.
//
// The frames come from a FrameSource (sim/frame_source.h); the folder is
// one consumer of them, SequenceFolderSink, so another consumer (the engine
// in memory) can take the same frames in the same drive. Frames stream with
// bounded memory: each is handed to one writer thread through a queue of at
// most `queue_frames` frames (PNG encoding runs beside the next render);
// nothing per frame is kept. Progress goes to stderr (a line every 10%).

#include <filesystem>
#include <memory>
#include <string>

#include "engine/model/aos.h"
#include "sim/frame_source.h"
#include "sim/sequence_request.h"
#include "worlds/world.h"

namespace hallway {

// What a written sequence holds, and where the time went.
struct SequenceSummary {
  int frames = 0;
  double fps = 0.0;       // the sequence's frame rate (Hz), not the writing speed
  std::string route;      // the node ids driven through
  int observed_walls = 0; // truth walls seen at the last frame
  int truth_walls = 0;
  Aos final_aos;          // the truth Aos at the last frame
  double seconds_total = 0.0;
  double seconds_render = 0.0;  // renderer calls (main thread)
  double seconds_truth = 0.0;   // visibility, knowledge, AOS, region (main thread)
  double seconds_encode = 0.0;  // image encoding and file writes (writer thread)
  double seconds_wait = 0.0;    // main thread blocked on a full queue
  // e.g. "120 frames (10 Hz, 3.1 s of wall clock), route 0,1,2, 7/9 walls observed, final truth AOS: 3 opportunities (observed, observed, observed) at a place"
  std::string OneLine() const;
};

// The sequence folder as a consumer of a drive's frames. The constructor
// prepares out_dir (new, empty, or a sequence replaced with
// `request.replace`) and writes camera.json and world.json; Consume queues a
// frame's images and truth for the writer thread and adds its lines to the
// text files; Finish writes the text files and, last, manifest.json. Throws
// OutputError for a folder or file that cannot be written. `world` and
// `source` must outlive the sink (Finish reads the route and the timings).
class SequenceFolderSink final : public FrameConsumer {
 public:
  SequenceFolderSink(const World& world, const SequenceRequest& request, const FrameSource& source, const std::filesystem::path& out_dir);
  ~SequenceFolderSink() override;
  void Consume(const SimFrame& frame) override;
  // Call once, after the last frame: the sequence is complete only then.
  SequenceSummary Finish();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Renders and writes the sequence; prints progress to stderr. Throws
// InputError for a bad route or options, OutputError for a folder or file
// that cannot be written or an out_dir that is not empty (see `replace`).
// Every file is written whole (WriteFileAtomically) and manifest.json,
// holding the size of every file, last: until then the folder reads as an
// incomplete sequence.
SequenceSummary WriteSequence(const World& world, const SequenceRequest& request, const std::filesystem::path& out_dir);

// The same with a renderer the caller made (tests pass a fake one).
SequenceSummary WriteSequence(const World& world, const SequenceRequest& request, Renderer& renderer, const std::filesystem::path& out_dir);

// The demo's settings: `--route auto`, 320 x 133 pixels (82 degrees), no progress lines.
SequenceRequest ShortSequenceRequest();
// For `hallway demo`: a short sequence (at most `max_frames` frames) of
// `world` written to out_dir, returning SequenceSummary::OneLine().
std::string WriteShortSequence(const World& world, const std::filesystem::path& out_dir, int max_frames = 100,
                               SequenceRequest request = ShortSequenceRequest());

}  // namespace hallway
