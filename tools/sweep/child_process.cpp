#include "tools/sweep/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace hallway::sweep {

std::string ChildOutcome::ToString(double timeout) const {
  switch (kind) {
    case Kind::kExited: return "exit " + std::to_string(code);
    case Kind::kSignalled: return "signal " + std::to_string(code) + " (" + strsignal(code) + ")";
    case Kind::kTimedOut: {
      char buf[64];
      std::snprintf(buf, sizeof buf, "timed out after %g s", timeout);
      return buf;
    }
  }
  return "";
}

Child Child::Spawn(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log_path = log.string();
  Child c;
  c.start_ = std::chrono::steady_clock::now();
  c.pid_ = fork();
  if (c.pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (c.pid_ == 0) {
    setpgid(0, 0);
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (in >= 0) dup2(in, 0);
    if (out >= 0) dup2(out, 1), dup2(out, 2);
    execv(args[0], args.data());
    std::fprintf(stderr, "exec %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  setpgid(c.pid_, c.pid_);  // also here: no race with a Kill right after Spawn
  return c;
}

bool Child::Poll(double timeout_seconds, ChildOutcome* outcome) {
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (r == pid_) {
    kill(-pid_, SIGKILL);  // anything the case left behind in its group
    outcome->seconds = elapsed;
    if (WIFSIGNALED(status)) outcome->kind = ChildOutcome::Kind::kSignalled, outcome->code = WTERMSIG(status);
    else outcome->kind = ChildOutcome::Kind::kExited, outcome->code = WEXITSTATUS(status);
    return true;
  }
  if (timeout_seconds > 0 && elapsed > timeout_seconds) {
    Kill();
    outcome->kind = ChildOutcome::Kind::kTimedOut;
    outcome->code = 0;
    outcome->seconds = elapsed;
    return true;
  }
  return false;
}

void Child::Kill() {
  if (pid_ <= 0) return;
  kill(-pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

ChildOutcome RunChild(const std::vector<std::string>& argv, const std::filesystem::path& log, double timeout_seconds) {
  Child c = Child::Spawn(argv, log);
  ChildOutcome outcome;
  while (!c.Poll(timeout_seconds, &outcome)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return outcome;
}

std::filesystem::path SelfExecutable() { return std::filesystem::read_symlink("/proc/self/exe"); }

std::string LastLine(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (last.size() > 300) last = last.substr(0, 300) + "...";
  return last;
}

}  // namespace hallway::sweep
