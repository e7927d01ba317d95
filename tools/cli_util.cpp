#include "tools/cli_util.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string_view>
#include <sstream>

#include <CLI/CLI.hpp>

#include "engine/core/error.h"
#include "engine/core/number_text.h"

namespace hallway::tools {

std::vector<double> ParseNumbers(const std::string& text, const std::string& flag) {
  // Every item between commas is one number, exactly (ParseFiniteDouble):
  // "1,2,3," (an empty item), " 1,2,3", "1,2,3 " and "0x10" are all refused.
  std::vector<double> out;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    std::string_view item = std::string_view(text).substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    double scale = 1.0;
    if (item.size() > 3 && item.substr(item.size() - 3) == "deg") {
      scale = std::numbers::pi / 180.0;
      item.remove_suffix(3);
    }
    const std::optional<double> x = ParseFiniteDouble(item);
    if (!x) ThrowInputError(flag, Quoted(text) + " is not a list of finite numbers separated by commas");
    out.push_back(*x * scale);
    if (comma == std::string::npos) return out;
    begin = comma + 1;
  }
}

Pose2 ParsePose(const std::string& text, const std::string& flag) {
  const std::vector<double> v = ParseNumbers(text, flag);
  if (v.size() != 3) ThrowInputError(flag, "expected X,Y,THETA (got " + Quoted(text) + ")");
  return {v[0], v[1], WrapAngle(v[2])};
}

void RunCommand(const std::string& command, const std::function<int()>& body) {
  int code = kExitOk;
  try {
    code = body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "hallway %s: error: %s\n", command.c_str(), OneLine(e.what()).c_str());
    code = kExitBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "hallway %s: error: %s\n", command.c_str(), OneLine(e.what()).c_str());
    code = kExitOutputFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallway %s: internal error: %s\n", command.c_str(), OneLine(e.what()).c_str());
    code = kExitFailure;
  }
  if (code != kExitOk) throw CLI::RuntimeError(code);
}

std::uint64_t ParseSeed(const std::string& text, const std::string& flag) {
  const std::optional<std::uint64_t> seed = ParseUInt64(text);
  if (!seed) ThrowInputError(flag, "must be an integer in [0, 2^64 - 1] (got " + Quoted(text) + ")");
  return *seed;
}

CLI::Validator NonNegative(double max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        const std::optional<double> x = ParseFiniteDouble(text);
        if (!x || !(*x >= 0.0 && *x <= max)) return "must be a number in [0, " + FormatNumber(max) + "] (got " + Quoted(text) + ")";
        return "";
      },
      "NONNEGATIVE");
}

CLI::Validator NonEmpty() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "must not be empty (a file or folder name)" : ""; },
                        "NONEMPTY");
}

}  // namespace hallway::tools
