#pragma once
// Child processes for the sweep: each case (and each shrink attempt) runs
// as `hallway sweep case ...` in its own process group, so a crash, a hang
// or a leak of one case cannot take the sweep down. POSIX only.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace hallway::sweep {

struct ChildOutcome {
  enum class Kind { kExited, kSignalled, kTimedOut };
  Kind kind = Kind::kExited;
  int code = 0;  // exit code, or the signal number
  double seconds = 0.0;
  // "exit 1", "signal 6 (Aborted)", "timed out after 30 s"
  std::string ToString(double timeout) const;
};

class Child {
 public:
  // Starts argv[0] with argv, stdout and stderr appended to `log`, stdin
  // /dev/null, in a new process group. Throws std::runtime_error when fork fails.
  static Child Spawn(const std::vector<std::string>& argv, const std::filesystem::path& log);
  // True once the child has ended (fills *outcome), killing it first when
  // it has run longer than timeout_seconds (> 0).
  bool Poll(double timeout_seconds, ChildOutcome* outcome);
  // Kills the whole process group and reaps the child.
  void Kill();
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::chrono::steady_clock::time_point start_;
};

// Spawn, then Poll every few milliseconds until the child ends.
ChildOutcome RunChild(const std::vector<std::string>& argv, const std::filesystem::path& log, double timeout_seconds);

// This executable's path (/proc/self/exe), for re-running it as a child.
std::filesystem::path SelfExecutable();

// The last non-empty line of a text file ("" when none), at most 300 characters.
std::string LastLine(const std::filesystem::path& file);

}  // namespace hallway::sweep
