#pragma once
// Small helpers shared by the subcommands: parsing of "X,Y,THETA" style
// arguments and the one error policy of the command line (README,
// "Errors"): an InputError becomes "hallway <cmd>: error: <message>" on
// stderr and exit code 2, an OutputError the same line and exit code 3.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "engine/geometry/pose2.h"

namespace hallway::tools {

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;    // the work ran but a check failed
inline constexpr int kExitBadInput = 2;   // bad flags, files or fields
inline constexpr int kExitOutputFailed = 3;  // an output folder or file could not be written

// Parses "x,y,theta" (theta in radians; "x,y,90deg" in degrees).
// Throws InputError naming `flag`.
Pose2 ParsePose(const std::string& text, const std::string& flag);
// Parses a comma-separated list of numbers.
std::vector<double> ParseNumbers(const std::string& text, const std::string& flag);

// A CLI11 check for numbers >= 0 whose message reads "must be >= 0 (got
// -1)" (CLI::NonNegativeNumber prints the whole range of a double).
CLI::Validator NonNegative();

// Runs body(), mapping InputError and OutputError to the error policy
// above; other exceptions are reported as internal errors (exit 1), never a
// crash.
// Throws CLI::RuntimeError(code) so CLI11 exits with it.
void RunCommand(const std::string& command, const std::function<int()>& body);

}  // namespace hallway::tools
