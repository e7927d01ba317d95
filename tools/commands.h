#pragma once
// The subcommands of the `hallway` binary, one file each (cmd_<name>.cpp).
// Each Add*Command registers its subcommand, options and callback on `app`.

#include <CLI/CLI.hpp>

namespace hallway::tools {

void AddGenCommand(CLI::App& app);     // cmd_gen.cpp:    worlds from layouts or specs
void AddAosCommand(CLI::App& app);     // cmd_aos.cpp:    the AOS of a PSM at a pose
void AddRenderCommand(CLI::App& app);  // cmd_render.cpp: images of a world, or a sequence
void AddTruthCommand(CLI::App& app);   // cmd_truth.cpp:  per-frame truth of a sequence
void AddDemoCommand(CLI::App& app);    // cmd_demo.cpp:   the main job on the default worlds
void AddBenchCommand(CLI::App& app);   // cmd_bench.cpp:  hallway bench NAME
void AddRunCommand(CLI::App& app);     // cmd_run.cpp:    the engine over a sequence
void AddEvalCommand(CLI::App& app);    // cmd_eval.cpp:   a run scored against the truth
void AddVizCommand(CLI::App& app);     // cmd_viz.cpp:    pictures of an engine run
void AddSweepCommand(CLI::App& app);   // cmd_sweep.cpp:  sweeps of sampled worlds, shards, shrinking
void AddReportCommand(CLI::App& app);  // cmd_report.cpp: the static report page of runs and sweeps

}  // namespace hallway::tools
