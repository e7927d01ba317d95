// hallway: the command line of the test bed and engine. See `hallway --help`.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

#include "engine/core/error.h"
#include "engine/core/version.h"
#include "tools/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"hallway: synthetic corridor worlds, renderers, sequences, and the PSM/AOS engine"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hallway " + std::string(hallway::kVersion));
  hallway::tools::AddGenCommand(app);
  hallway::tools::AddAosCommand(app);
  hallway::tools::AddRenderCommand(app);
  hallway::tools::AddTruthCommand(app);
  hallway::tools::AddDemoCommand(app);
  hallway::tools::AddBenchCommand(app);
  hallway::tools::AddRunCommand(app);
  hallway::tools::AddEvalCommand(app);
  hallway::tools::AddVizCommand(app);
  hallway::tools::AddSweepCommand(app);
  hallway::tools::AddReportCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version (exit 0), and a subcommand's own exit code
    // (RunCommand: it has printed its one line already), go through CLI11.
    if (e.get_exit_code() == 0 || e.get_name() == "RuntimeError") return app.exit(e);
    // A bad flag: one line on stderr and exit 2, the command line's contract.
    // OneLine: CLI11 echoes the value raw (a newline, or 10 MB, in a flag).
    std::string message = e.what();
    std::replace(message.begin(), message.end(), '\n', ' ');
    std::fprintf(stderr, "hallway: error: %s (see --help)\n", hallway::OneLine(message, 500).c_str());
    return 2;
  }
  return 0;
}
