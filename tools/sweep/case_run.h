#pragma once
// One case of a sweep, run in this process: gen -> route -> the drive's
// frames -> the stages that check them (the truth checks, then the engine
// and its score: engine_stage.h). Every failure is recorded with its stage,
// rule and frame; the pipeline stops only where a later stage cannot run
// (no world, no route, no frames).
//
// The frames reach the stages in one of two ways (CaseMode): in memory,
// each frame handed to every stage as it is rendered (FrameStage, nothing
// written), or through a sequence folder that the stages read back
// (SequenceStage; the folder and the engine's run/ stay for people).

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/json_reader.h"
#include "sim/frame_source.h"
#include "sim/frame_truth.h"
#include "tools/sweep/sweep_spec.h"
#include "worlds/world.h"

namespace hallway::sweep {

inline constexpr std::string_view kResultSchema = "hallway.sweep-result/1";

struct Failure {
  std::string stage;   // gen, world, inject, route, sequence, truth, engine, error, crash, timeout
  std::string rule;    // e.g. "found-twice", "margin", "psm-invalid"
  int frame = -1;      // -1: not tied to a frame
  std::string detail;  // for people
  std::string reason() const { return stage + "/" + rule; }
};

// What a stage found in a written sequence.
struct StageOutcome {
  std::vector<Failure> failures;
  std::map<std::string, double> figures;
  // The stage's figures of each failing frame (its first few).
  std::map<int, Json> frame_figures;
  // Seconds of the stage's parts (the case records the stage's whole time
  // under its name).
  std::map<std::string, double> times;
};

// A check of a written sequence folder (TruthChecks here, EngineStage in
// engine_stage.h).
class SequenceStage {
 public:
  virtual ~SequenceStage() = default;
  virtual std::string name() const = 0;
  virtual StageOutcome Run(const std::filesystem::path& sequence_dir, const World& world) const = 0;
};

// The invariants of tests/testing on every frame's truth: the knowledge Psm
// is valid and the truth Aos at the frame's pose keeps every AOS invariant.
class TruthChecks final : public SequenceStage {
 public:
  std::string name() const override { return "truth"; }
  StageOutcome Run(const std::filesystem::path& sequence_dir, const World& world) const override;
};

// A check of a drive's frames as they are made: the same checks as a
// SequenceStage, fed in memory (TruthFrameChecks here, EngineFrameStage in
// engine_stage.h). Finish, after the last frame, gives what it found.
class FrameStage : public FrameConsumer {
 public:
  virtual std::string name() const = 0;
  virtual StageOutcome Finish() = 0;
};

class TruthTally;  // the per-frame truth checks both TruthChecks and TruthFrameChecks run

// TruthChecks on each frame's truth and exact robot pose.
class TruthFrameChecks final : public FrameStage {
 public:
  TruthFrameChecks();
  ~TruthFrameChecks() override;
  std::string name() const override { return "truth"; }
  void Consume(const SimFrame& frame) override;
  StageOutcome Finish() override;

 private:
  std::unique_ptr<TruthTally> tally_;
};

// The stages case `c` runs after its sequence is written, in order: the
// truth checks, then the engine stage unless c.engine.run is false.
std::vector<std::unique_ptr<SequenceStage>> StagesFor(const CaseSpec& c);
// The same stages fed in memory.
std::vector<std::unique_ptr<FrameStage>> FrameStagesFor(const CaseSpec& c);

// How a case's frames reach its stages.
enum class CaseMode {
  kInMemory,  // each frame to FrameStagesFor(c) as it is rendered; nothing written
  kOnDisk,    // out_dir/sequence written, then StagesFor(c) on it (and out_dir/run)
};

// What the truth of one frame holds, for people reading a failure.
Json TruthFigures(const FrameTruth& truth, const Pose2& pose);

struct CaseResult {
  int index = -1;
  std::string family;
  std::map<std::string, double> params;
  std::map<std::string, int> bins;
  bool passed = true;
  std::string reason;                      // the first failure's stage/rule ("" when passed)
  std::vector<Failure> failures;           // the first kMaxFailureDetails
  std::map<std::string, int> failure_counts;  // every failure, by reason
  std::vector<int> failing_frames;         // sorted
  Json first_failing_frame;                // figures of the earliest failing frame, or null
  std::map<std::string, double> figures;   // nodes, edges, frames, walls, ...
  std::map<std::string, double> times;     // seconds per stage, and "total"
  std::string route;                       // the node ids driven
};

inline constexpr std::size_t kMaxFailureDetails = 8;

// Adds a failure (counts it; keeps its detail while fewer than kMaxFailureDetails).
void AddFailure(CaseResult& result, Failure failure);

Json ToJson(const CaseResult& result);
CaseResult CaseResultFromJson(const JsonReader& reader);

// Runs the case (kOnDisk: writing its sequence to out_dir/sequence). Never
// throws for a failing case: every error becomes a Failure. Both modes give
// the same verdicts, counts and percentages; the error medians differ by
// rounding (on disk the engine reads poses with 9 decimals: < 1e-7).
CaseResult RunCase(const CaseSpec& c, const std::filesystem::path& out_dir, CaseMode mode = CaseMode::kInMemory);

}  // namespace hallway::sweep
