#pragma once
// The summary of a sweep from the results.jsonl of any number of output
// folders (shards): pass rate ("accuracy" of the truth checks; the engine's
// accuracy once its stage runs) per family and per parameter bin, failures
// counted by reason, the shrunk failures, and (optionally) where the time
// went with the slowest cases. Everything but "timing" is a pure function of
// the set of case results, so the shards of a sweep merge into exactly the
// unsharded run's summary.

#include <filesystem>
#include <string>
#include <vector>

#include "tools/sweep/case_run.h"

namespace hallway::sweep {

inline constexpr std::string_view kSummarySchema = "hallway.sweep-summary/1";

// Every case result of the folders, one per case index (the first found),
// sorted by index. Throws InputError for a folder without results.jsonl.
std::vector<CaseResult> ReadResults(const std::vector<std::filesystem::path>& dirs);

struct SummaryOptions {
  bool timing = true;  // include the "timing" section (differs run to run)
  int slowest = 10;
};

// `dirs` are searched for failures/<case>/failure.json (the shrunk failures).
Json Summarize(const std::vector<CaseResult>& results, const std::vector<std::filesystem::path>& dirs, const SummaryOptions& options);

// The summary as a table for people.
std::string SummaryTable(const Json& summary);

}  // namespace hallway::sweep
