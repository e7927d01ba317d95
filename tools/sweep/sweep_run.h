#pragma once
// Running a sweep (or one shard of it) on this machine: every case in a
// child process (`hallway sweep case SWEEP --index I`), at most `jobs` at a
// time, each killed after `timeout` seconds. One JSON line per case is
// appended to out/results.jsonl as it ends; cases already there are skipped,
// so an interrupted sweep resumes. A case's scratch folder
// (out/scratch/cNNNNNNN) is deleted when it passes and kept as
// out/failures/cNNNNNNN/original when it fails; then each failure of the
// shard is shrunk (shrink.h) into out/failures/cNNNNNNN. Progress on stderr.

#include <filesystem>
#include <set>
#include <string>

#include "tools/sweep/sweep_spec.h"

namespace hallway::sweep {

struct RunOptions {
  std::filesystem::path sweep_file;
  std::filesystem::path out;
  std::filesystem::path executable;  // the hallway binary
  int shard = 0;                     // this shard, 0 .. shards-1: the cases with index % shards == shard
  int shards = 1;
  int jobs = 1;
  double timeout = 120.0;  // seconds per case
  bool shrink = true;
  int shrink_attempts = 40;
  bool progress = true;
  // Each case writes its sequence (and the engine's run/) to disk and checks
  // it there (CaseMode::kOnDisk), instead of feeding its stages in memory.
  bool write_sequences = false;
};

struct RunStats {
  int shard_cases = 0;  // cases of this shard
  int skipped = 0;      // already in results.jsonl
  int ran = 0;
  int failed = 0;       // of those run
  int shrunk = 0;
  double seconds = 0.0;
};

// "K/N" -> (K, N); throws InputError naming --shard unless 0 <= K < N.
std::pair<int, int> ParseShard(const std::string& text);

// The case name used for folders: "c0000042".
std::string CaseName(int index);

// Case indices with a complete line in results.jsonl (a torn last line is ignored).
std::set<int> CasesDone(const std::filesystem::path& results_file);

RunStats RunSweep(const Sweep& sweep, const RunOptions& options);

}  // namespace hallway::sweep
