#include "tools/cli_util.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include <CLI/CLI.hpp>

#include "engine/core/error.h"

namespace hallway::tools {

std::vector<double> ParseNumbers(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double scale = 1.0;
    if (item.size() > 3 && item.substr(item.size() - 3) == "deg") {
      scale = std::numbers::pi / 180.0;
      item.resize(item.size() - 3);
    }
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      ThrowInputError(flag, "\"" + text + "\" is not a list of numbers");
    }
    if (used != item.size() || !std::isfinite(x)) ThrowInputError(flag, "\"" + text + "\" is not a list of finite numbers");
    out.push_back(x * scale);
  }
  return out;
}

Pose2 ParsePose(const std::string& text, const std::string& flag) {
  const std::vector<double> v = ParseNumbers(text, flag);
  if (v.size() != 3) ThrowInputError(flag, "expected X,Y,THETA (got \"" + text + "\")");
  return {v[0], v[1], WrapAngle(v[2])};
}

void RunCommand(const std::string& command, const std::function<int()>& body) {
  int code = kExitOk;
  try {
    code = body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "hallway %s: error: %s\n", command.c_str(), e.what());
    code = kExitBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "hallway %s: error: %s\n", command.c_str(), e.what());
    code = kExitOutputFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallway %s: internal error: %s\n", command.c_str(), e.what());
    code = kExitFailure;
  }
  if (code != kExitOk) throw CLI::RuntimeError(code);
}

CLI::Validator NonNegative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0.0;
        if (!CLI::detail::lexical_cast(text, x) || !(x >= 0.0)) return "must be a number >= 0 (got " + text + ")";
        return "";
      },
      "NONNEGATIVE");
}

}  // namespace hallway::tools
