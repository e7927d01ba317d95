#include "tools/sweep/sweep_run.h"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iterator>
#include <thread>

#include "engine/core/error.h"
#include "tools/sweep/case_run.h"
#include "tools/sweep/child_process.h"
#include "tools/sweep/shrink.h"

namespace hallway::sweep {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Appends one line with a single write (lines of concurrent writers never interleave).
void AppendLine(const fs::path& file, const std::string& line) {
  const int fd = open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) ThrowInputError(file.string(), "cannot open for appending");
  const std::string text = line + "\n";
  const ssize_t n = write(fd, text.data(), text.size());
  close(fd);
  if (n != static_cast<ssize_t>(text.size())) ThrowInputError(file.string(), "short write");
}

// A sweep killed while appending leaves a torn last line: cut it off, so the
// next line appended starts on a line of its own (its case runs again).
void CutTornTail(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size == 0) return;
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.back() == '\n') return;
  const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  fs::resize_file(file, keep);
}

std::string Duration(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, static_cast<int>(s) % 3600 / 60);
  return buf;
}

class Progress {
 public:
  Progress(bool on, int total, int done_before) : on_(on), total_(total), done_(done_before), start_done_(done_before) {}
  void Done(bool failed) {
    ++done_;
    failed_ += failed ? 1 : 0;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    if (!on_ || (done_ != total_ && elapsed - last_ < 2.0)) return;
    last_ = elapsed;
    const int ran = done_ - start_done_;
    const double left = ran > 0 ? elapsed / ran * (total_ - done_) : 0.0;
    std::fprintf(stderr, "sweep: %d/%d done, %d failed, %.1f cases/min, %s left\n", done_, total_, failed_, ran / elapsed * 60.0,
                 Duration(left).c_str());
  }

 private:
  bool on_;
  int total_, done_, start_done_, failed_ = 0;
  Clock::time_point start_ = Clock::now();
  double last_ = -1e9;
};

// The case as the child would have drawn it, or (when its family admits no
// world) just its number and family.
CaseSpec CaseOrStub(const Sweep& sweep, int index) {
  try {
    return SampleCase(sweep, index);
  } catch (const InputError&) {
    CaseSpec c;
    c.sweep = sweep.name;
    c.index = index;
    c.family = sweep.families[static_cast<std::size_t>(index) % sweep.families.size()].name;
    return c;
  }
}

struct Job {
  int index = 0;
  Child child;
  fs::path dir;
};

}  // namespace

std::pair<int, int> ParseShard(const std::string& text) {
  int k = -1, n = -1;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 0 || k >= n)
    ThrowInputError("--shard", "must be K/N with 0 <= K < N (got " + Quoted(text) + ")");
  return {k, n};
}

std::string CaseName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "c%07d", index);
  return buf;
}

std::set<int> CasesDone(const fs::path& results_file) {
  std::set<int> done;
  std::ifstream in(results_file);
  std::string line;
  while (std::getline(in, line)) {
    try {
      const Json j = Json::parse(line);
      done.insert(static_cast<int>(CaseResultFromJson(JsonReader(j, "")).index));
    } catch (const std::exception&) {
      // a torn line of an interrupted sweep: its case runs again
    }
  }
  return done;
}

RunStats RunSweep(const Sweep& sweep, const RunOptions& o) {
  const auto t_start = Clock::now();
  RunStats stats;
  fs::create_directories(o.out / "scratch");
  fs::create_directories(o.out / "failures");
  const fs::path results = o.out / "results.jsonl";
  CutTornTail(results);
  const std::set<int> done = CasesDone(results);
  std::deque<int> todo;
  for (int i = o.shard; i < sweep.cases; i += o.shards) {
    ++stats.shard_cases;
    if (done.count(i)) ++stats.skipped;
    else todo.push_back(i);
  }
  Progress progress(o.progress, stats.shard_cases, stats.skipped);
  std::vector<Job> running;
  std::vector<int> failed;
  const std::string sweep_file = fs::absolute(o.sweep_file).string();
  while (!todo.empty() || !running.empty()) {
    while (!todo.empty() && static_cast<int>(running.size()) < o.jobs) {
      const int i = todo.front();
      todo.pop_front();
      const fs::path dir = o.out / "scratch" / CaseName(i);
      fs::remove_all(dir);
      fs::create_directories(dir);
      std::vector<std::string> args = {o.executable.string(), "sweep", "case", sweep_file, "--index", std::to_string(i), "--out", dir.string()};
      if (o.write_sequences) args.push_back("--write-sequence");
      running.push_back({i, Child::Spawn(args, dir / "log.txt"), dir});
    }
    bool any = false;
    for (std::size_t k = 0; k < running.size();) {
      ChildOutcome outcome;
      if (!running[k].child.Poll(o.timeout, &outcome)) {
        ++k;
        continue;
      }
      any = true;
      const Job job = running[k];
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      CaseResult r;
      bool have = false;
      if (outcome.kind == ChildOutcome::Kind::kExited && (outcome.code == 0 || outcome.code == 1) && fs::exists(job.dir / "result.json")) {
        try {
          const Json j = ReadJsonFile(job.dir / "result.json");
          r = CaseResultFromJson(JsonReader(j, ""));
          have = true;
        } catch (const InputError&) {
        }
      }
      if (!have) r = ResultOfLostChild(CaseOrStub(sweep, job.index), outcome, o.timeout, job.dir / "log.txt");
      r.times["process"] = outcome.seconds;
      if (r.passed) {
        fs::remove_all(job.dir);
      } else {
        // The record and the case go with the kept folder, for the shrinker.
        WriteJsonFile(job.dir / "result.json", ToJson(r));
        if (!fs::exists(job.dir / "case.json")) WriteJsonFile(job.dir / "case.json", ToJson(CaseOrStub(sweep, job.index)));
        const fs::path keep = o.out / "failures" / CaseName(job.index) / "original";
        fs::remove_all(keep);
        fs::create_directories(keep.parent_path());
        fs::rename(job.dir, keep);
        failed.push_back(job.index);
        ++stats.failed;
      }
      AppendLine(results, ToJson(r).dump());
      ++stats.ran;
      progress.Done(!r.passed);
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }

  if (o.shrink) {
    // Every failure of this shard without a shrunk result yet (also those of
    // an earlier, interrupted run).
    std::vector<int> to_shrink;
    for (int i = o.shard; i < sweep.cases; i += o.shards)
      if (fs::exists(o.out / "failures" / CaseName(i) / "original") && !fs::exists(o.out / "failures" / CaseName(i) / "failure.json"))
        to_shrink.push_back(i);
    std::vector<std::pair<int, Child>> shrinking;
    std::size_t next = 0;
    const double shrink_timeout = o.timeout * (o.shrink_attempts + 2);
    while (next < to_shrink.size() || !shrinking.empty()) {
      while (next < to_shrink.size() && static_cast<int>(shrinking.size()) < o.jobs) {
        const fs::path dir = o.out / "failures" / CaseName(to_shrink[next]);
        shrinking.emplace_back(to_shrink[next],
                               Child::Spawn({o.executable.string(), "sweep", "shrink", (dir / "original").string(), "--out", dir.string(), "--timeout",
                                             std::to_string(o.timeout), "--attempts", std::to_string(o.shrink_attempts)},
                                            dir / "shrink_log.txt"));
        ++next;
      }
      bool any = false;
      for (std::size_t k = 0; k < shrinking.size();) {
        ChildOutcome outcome;
        if (!shrinking[k].second.Poll(shrink_timeout, &outcome)) {
          ++k;
          continue;
        }
        any = true;
        if (o.progress)
          std::fprintf(stderr, "sweep: shrunk %s (%s)\n", CaseName(shrinking[k].first).c_str(), outcome.ToString(shrink_timeout).c_str());
        ++stats.shrunk;
        shrinking.erase(shrinking.begin() + static_cast<std::ptrdiff_t>(k));
      }
      if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  std::error_code ec;
  fs::remove(o.out / "scratch", ec);  // only when empty
  stats.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  return stats;
}

}  // namespace hallway::sweep
