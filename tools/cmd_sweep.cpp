// `hallway sweep SWEEP.json --out DIR [--shard K/N] [--jobs J] [--timeout S]`:
// a sweep of sampled worlds, each case in a child process (tools/sweep/).
//   hallway sweep case SWEEP.json --index I --out DIR   one case, rebuilt from the sweep
//   hallway sweep case --case CASE.json --out DIR       one case from its case file
//   hallway sweep shrink FAILED_CASE_DIR --out DIR      shrink a failure (the sweep does this itself)
//   hallway sweep merge DIR... --out SUMMARY.json       the summary of any number of shards
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/sweep/case_run.h"
#include "tools/sweep/child_process.h"
#include "tools/sweep/shrink.h"
#include "tools/sweep/summary.h"
#include "tools/sweep/sweep_run.h"
#include "tools/sweep/sweep_spec.h"

namespace hallway::tools {
namespace {

namespace fs = std::filesystem;
using namespace hallway::sweep;

struct SweepArgs {
  std::string sweep_file;
  std::string out;
  std::string shard = "0/1";
  int jobs = 1;
  double timeout = 120.0;
  bool no_shrink = false;
  bool write_sequences = false;  // sweep --write-sequences, sweep case --write-sequence
  int shrink_attempts = 40;
  // case
  int index = -1;
  std::string case_file;
  // shrink
  std::string failed_dir;
  // merge
  std::vector<std::string> dirs;
  bool no_timing = false;
};

int RunSweepCommand(const SweepArgs& a) {
  if (a.sweep_file.empty()) ThrowInputError("sweep", "give a sweep file (hallway.sweep/1), or a subcommand: case, shrink, merge");
  if (a.out.empty()) ThrowInputError("--out", "required");
  if (a.jobs < 1 || a.jobs > 256) ThrowInputError("--jobs", "must be in [1, 256] (got " + std::to_string(a.jobs) + ")");
  if (!(a.timeout > 0)) ThrowInputError("--timeout", "must be > 0 seconds");
  const Sweep sweep = ReadSweepFile(a.sweep_file);
  RunOptions o;
  o.sweep_file = a.sweep_file;
  o.out = a.out;
  o.executable = SelfExecutable();
  std::tie(o.shard, o.shards) = ParseShard(a.shard);
  o.jobs = a.jobs;
  o.timeout = a.timeout;
  o.shrink = !a.no_shrink;
  o.shrink_attempts = a.shrink_attempts;
  o.write_sequences = a.write_sequences;
  const RunStats s = RunSweep(sweep, o);
  std::printf("sweep %s shard %d/%d: %d cases (%d done before), ran %d in %.1f s (%.1f cases/min), %d failed, %d shrunk -> %s/results.jsonl\n",
              sweep.name.c_str(), o.shard, o.shards, s.shard_cases, s.skipped, s.ran, s.seconds, s.seconds > 0 ? s.ran / s.seconds * 60 : 0.0,
              s.failed, s.shrunk, a.out.c_str());
  return kExitOk;
}

int RunCaseCommand(const SweepArgs& a) {
  if (a.case_file.empty() == (a.sweep_file.empty() || a.index < 0))
    ThrowInputError("sweep case", "give either SWEEP.json --index I or --case CASE.json");
  const fs::path out = a.out;
  fs::create_directories(out);
  CaseSpec c;
  CaseResult r;
  bool sampled = true;
  if (!a.case_file.empty()) {
    c = ReadCaseFile(a.case_file);
  } else {
    const Sweep sweep = ReadSweepFile(a.sweep_file);
    if (a.index >= sweep.cases) ThrowInputError("--index", "must be < the sweep's " + std::to_string(sweep.cases) + " cases");
    try {
      c = SampleCase(sweep, a.index);
    } catch (const InputError& e) {
      // A family whose ranges admit no world: a failure of this case.
      sampled = false;
      r.index = a.index;
      r.family = sweep.families[static_cast<std::size_t>(a.index) % sweep.families.size()].name;
      AddFailure(r, {"gen", "no-layout", -1, e.what()});
    }
  }
  if (sampled) {
    if (a.case_file.empty() || fs::absolute(a.case_file) != fs::absolute(out / "case.json")) WriteJsonFile(out / "case.json", ToJson(c));
    r = RunCase(c, out, a.write_sequences ? CaseMode::kOnDisk : CaseMode::kInMemory);
  }
  WriteJsonFile(out / "result.json", ToJson(r));
  std::printf("case %d (%s): %s%s%s\n", r.index, r.family.c_str(), r.passed ? "pass" : "FAIL ", r.reason.c_str(),
              r.failures.empty() ? "" : (": " + r.failures.front().detail).c_str());
  return r.passed ? kExitOk : kExitFailure;
}

int RunShrinkCommand(const SweepArgs& a) {
  if (a.out.empty()) ThrowInputError("--out", "required");
  const fs::path dir = a.failed_dir;
  const CaseSpec c = ReadCaseFile(dir / "case.json");
  const Json j = ReadJsonFile(dir / "result.json");
  const CaseResult r = WithFileContext(dir / "result.json", [&] { return CaseResultFromJson(JsonReader(j, "")); });
  if (r.passed) ThrowInputError((dir / "result.json").string(), "the case passed: nothing to shrink");
  ShrinkOptions o{SelfExecutable(), a.timeout, a.shrink_attempts};
  const fs::path work = fs::path(a.out) / "shrink_work";
  const ShrinkOutcome s = Shrink(c, r, work, o);
  WriteShrunkFailure(c, r, s, work, a.out);
  fs::remove_all(work);
  std::printf("shrunk case %d (%s): %zu -> %zu nodes, %d -> %d frames in %d attempts (%zu steps) -> %s/world.json\n", c.index, r.reason.c_str(),
              c.world.graph.nodes.size(), s.smallest.world.graph.nodes.size(), c.trajectory.max_frames, s.smallest.trajectory.max_frames, s.attempts,
              s.steps.size(), a.out.c_str());
  return kExitOk;
}

int RunMergeCommand(const SweepArgs& a) {
  std::vector<fs::path> dirs(a.dirs.begin(), a.dirs.end());
  const std::vector<CaseResult> results = ReadResults(dirs);
  const Json summary = Summarize(results, dirs, {.timing = !a.no_timing});
  fs::path out = a.out;
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  WriteJsonFile(out, summary);
  const std::string table = SummaryTable(summary);
  fs::path txt = out;
  txt.replace_extension(".txt");
  std::ofstream(txt) << table;
  std::fputs(table.c_str(), stdout);
  return kExitOk;
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a sweep of sampled worlds (each case in a child process), or one of its parts");
  cmd->require_subcommand(0, 1);
  cmd->add_option("sweep", a->sweep_file, "Sweep file (hallway.sweep/1, docs/formats.md)");
  cmd->add_option("--out", a->out, "Output folder: results.jsonl, failures/ (created; an existing one is resumed)");
  cmd->add_option("--shard", a->shard, "Run shard K of N (0 <= K < N): the cases whose index % N == K")->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "Cases run at once (child processes)")->capture_default_str();
  cmd->add_option("--timeout", a->timeout, "Seconds a case may run before it is killed and recorded as a timeout")->capture_default_str();
  cmd->add_flag("--no-shrink", a->no_shrink, "Do not shrink the failures");
  cmd->add_option("--shrink-attempts", a->shrink_attempts, "Candidate cases tried per failure when shrinking")->capture_default_str();
  cmd->add_flag("--write-sequences", a->write_sequences,
                "Write each case's sequence and engine run to disk and check them there (default: the frames go to the checks and the engine in memory)");

  CLI::App* one = cmd->add_subcommand("case", "Run one case: SWEEP.json --index I, or --case CASE.json; writes case.json, result.json (and sequence/, run/ with --write-sequence)");
  one->add_option("sweep", a->sweep_file, "Sweep file");
  one->add_option("--index", a->index, "Case number in the sweep (0-based)");
  one->add_option("--case", a->case_file, "A case file (hallway.sweep-case/1) instead");
  one->add_option("--out", a->out, "Output folder (created)")->required();
  one->add_flag("--write-sequence", a->write_sequences, "Write the case's sequence/ and run/ and check them there (default: in memory, nothing written)");
  one->callback([a] { RunCommand("sweep case", [a] { return RunCaseCommand(*a); }); });

  CLI::App* shrink = cmd->add_subcommand("shrink", "Shrink a failed case (a folder with case.json and result.json) into --out");
  shrink->add_option("failed", a->failed_dir, "The failed case's folder (e.g. DIR/failures/c0000042/original)")->required();
  shrink->add_option("--out", a->out, "Where world.json, case.json, result.json, failure.json and sequence/ go")->required();
  shrink->add_option("--timeout", a->timeout, "Seconds per attempt")->capture_default_str();
  shrink->add_option("--attempts", a->shrink_attempts, "Candidate cases tried at most")->capture_default_str();
  shrink->callback([a] { RunCommand("sweep shrink", [a] { return RunShrinkCommand(*a); }); });

  CLI::App* merge = cmd->add_subcommand("merge", "Merge the results of sweep folders (shards) into one summary (JSON, and a .txt table)");
  merge->add_option("dirs", a->dirs, "Sweep output folders")->required();
  merge->add_option("--out", a->out, "Summary file (SUMMARY.json; the table goes to SUMMARY.txt)")->required();
  merge->add_flag("--no-timing", a->no_timing, "Leave out the timing section (it differs from run to run), for comparing summaries");
  merge->callback([a] { RunCommand("sweep merge", [a] { return RunMergeCommand(*a); }); });

  cmd->callback([a, cmd] {
    if (!cmd->get_subcommands().empty()) return;
    RunCommand("sweep", [a] { return RunSweepCommand(*a); });
  });
}

}  // namespace hallway::tools
