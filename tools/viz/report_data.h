#pragma once
// What `hallway report` reads, as the page's data (one JSON document the
// page's script draws from). Its inputs:
//   EVAL_DIR   a run folder that `hallway eval SEQ RUN` has scored: it holds
//              score.json (hallway.score/1) beside the run's summary.json
//              (hallway.run/1, naming the sequence) and NNNNNN.json;
//   SWEEP_DIR  a folder `hallway sweep` wrote: results.jsonl, failures/;
//   or a folder holding either one or two levels below (e.g. out/demo).
// Pure functions of the files: the same folders give the same data.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/json_reader.h"

namespace hallway::viz {

enum class ReportInputKind { kEval, kSweep };

struct ReportInput {
  ReportInputKind kind;
  std::filesystem::path dir;
  std::string name;  // the run's world (out/demo/T-1/run -> "T-1") or the folder's name
};

// The inputs the arguments name, in order (a parent folder's in sorted
// order). Throws InputError naming an argument that is none of them.
std::vector<ReportInput> FindReportInputs(const std::vector<std::filesystem::path>& arguments);

// One scored run: name, sequence, frames, headline (score.json's), tolerances,
// times_ms and engine_ms_per_frame (summary.json's), per frame psm/aos
// verdicts (0/1), reasons ("PSM: ...; ... | AOS: ..." or ""), truth_walls,
// map_probability, and the errors (angle in degrees, offset and endpoint
// in metres) pooled over its frames.
Json EvalRunData(const ReportInput& input);

// One sweep: its summary (tools/sweep/summary.h, with timing) and, per
// shrunk failure, its failure.json's replay command and folder.
Json SweepData(const ReportInput& input);

// A frame chosen for the gallery.
struct GalleryPick {
  int run = 0;  // index into the runs
  int frame = 0;
};
// The `count` worst frames of the runs (EvalRunData documents): both
// verdicts wrong first, then the AOS wrong, then the PSM wrong, more
// reasons first; at most ceil(count / runs) (and at least 2) a run, and
// never two within 15 frames of each other in one run.
std::vector<GalleryPick> PickWorstFrames(const std::vector<Json>& runs, int count);

// The page's document: {"seed", "pooled" (frame-weighted over the runs),
// "runs", "sweeps", "histograms" ({"angle_deg"|"offset_m"|"endpoint_m":
// {"edges", "counts"}}), "accuracy_bins" (by truth walls in the region and
// by the MAP's probability: frames, psm, aos correct)}; the gallery is added
// by the writer.
Json ReportData(const std::vector<Json>& runs, const std::vector<Json>& sweeps);

}  // namespace hallway::viz
