#pragma once
// Small helpers shared by the subcommands: parsing of "X,Y,THETA" style
// arguments and the one error policy of the command line (README,
// "Errors"): an InputError becomes "hallway <cmd>: error: <message>" on
// stderr and exit code 2, an OutputError the same line and exit code 3.

#include <cstdint>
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
// Parses a comma-separated list of numbers, each exactly one finite number
// (ParseFiniteDouble), an optional "deg" suffix each.
std::vector<double> ParseNumbers(const std::string& text, const std::string& flag);

// Parses a seed: a decimal integer in [0, 2^64 - 1] ("-1" and 2^64 are refused,
// not wrapped). Throws InputError naming `flag`.
std::uint64_t ParseSeed(const std::string& text, const std::string& flag);

// A CLI11 check for numbers in [0, max] whose message reads "must be a
// number in [0, 100000] (got \"-1\")" (CLI::NonNegativeNumber prints the
// whole range of a double). The default bound is that of figure radii.
CLI::Validator NonNegative(double max = 1e5);
// A CLI11 check that a file or folder name is not "" (`--png ''` used to
// write nothing, silently).
CLI::Validator NonEmpty();

// Runs body(), mapping InputError and OutputError to the error policy
// above; other exceptions are reported as internal errors (exit 1), never a
// crash.
// Throws CLI::RuntimeError(code) so CLI11 exits with it.
void RunCommand(const std::string& command, const std::function<int()>& body);

}  // namespace hallway::tools
