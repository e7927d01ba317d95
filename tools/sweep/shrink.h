#pragma once
// Shrinking a failing case: a greedy search for a smaller case that fails
// the same way (the same stage/rule as its first failure). Candidates, tried
// in order and restarted after each one that still fails: fewer frames (up
// to the first failing one; not for an engine accuracy failure, which is a
// share of the frames), no noise or blur, bare materials, the default
// camera, a dead end removed (a junction left straight-through is merged
// into one corridor), a loop edge removed, a dead-end arm halved, the whole
// layout scaled by 0.7. Each attempt runs in a child process (`hallway sweep
// case --case`), so a candidate that crashes or hangs is just rejected
// unless the original failed that way.

#include <filesystem>
#include <string>
#include <vector>

#include "tools/sweep/case_run.h"
#include "tools/sweep/child_process.h"
#include "tools/sweep/sweep_spec.h"

namespace hallway::sweep {

struct ShrinkCandidate {
  std::string step;  // "frames 12", "remove dead end 5", ...
  CaseSpec spec;
};

// The candidates one step smaller than `c`, each a valid world (pure).
std::vector<ShrinkCandidate> ShrinkCandidates(const CaseSpec& c, const CaseResult& failure);

struct ShrinkOptions {
  std::filesystem::path executable;  // the hallway binary
  double timeout = 120.0;            // per attempt (s)
  int max_attempts = 40;
};

struct ShrinkOutcome {
  CaseSpec smallest;
  CaseResult result;             // the smallest one's
  std::vector<std::string> steps;  // accepted, in order
  int attempts = 0;
};

// Runs the search in work_dir (attempts in work_dir/attempt, the best so
// far in work_dir/best, whose sequence is the smallest one's).
ShrinkOutcome Shrink(const CaseSpec& failing, const CaseResult& failure, const std::filesystem::path& work_dir, const ShrinkOptions& options);

// Runs one case in a child process: `hallway sweep case --case out/case.json
// --out out --write-sequence` (the attempt's sequence/ and run/ are kept). A child that ends without a result (crash, hang) gets one
// recording that (stage crash or timeout).
CaseResult RunCaseInChild(const CaseSpec& c, const std::filesystem::path& out_dir, const std::filesystem::path& executable, double timeout);

// The result of a case whose child ended without writing one.
CaseResult ResultOfLostChild(const CaseSpec& c, const ChildOutcome& outcome, double timeout, const std::filesystem::path& log);

// Writes out_dir/world.json (the smallest world), case.json, result.json,
// failure.json (reason, route, failing frames, the figures of the first
// failing frame, the steps, a command that replays it) and, when the
// smallest case wrote one, sequence/, run/ (the engine's) and
// first_failing_truth.json.
void WriteShrunkFailure(const CaseSpec& original, const CaseResult& original_result, const ShrinkOutcome& outcome,
                        const std::filesystem::path& work_dir, const std::filesystem::path& out_dir);

}  // namespace hallway::sweep
