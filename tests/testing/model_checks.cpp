#include "tests/testing/model_checks.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/testing/invariants.h"

namespace hallway::testing {

bool ExpectValidPsm(const Psm& psm) {
  const std::vector<Violation> violations = PsmViolations(psm);
  for (const Violation& v : violations) ADD_FAILURE() << v.detail;
  return violations.empty();
}

bool ExpectPsmNear(const Psm& actual, const Psm& expected, double tolerance) {
  bool ok = true;
  auto check = [&](bool cond, const std::string& what) {
    EXPECT_TRUE(cond) << what;
    ok = ok && cond;
    return cond;
  };
  if (!check(actual.walls.size() == expected.walls.size(),
             "wall count " + std::to_string(actual.walls.size()) + " != " + std::to_string(expected.walls.size())))
    return false;
  for (std::size_t i = 0; i < expected.walls.size(); ++i) {
    const Wall& a = actual.walls[i];
    const Wall& e = expected.walls[i];
    const std::string w = "walls[" + std::to_string(i) + "]";
    check(a.id == e.id, w + ".id");
    check(std::abs(a.line.alpha - e.line.alpha) <= tolerance, w + ".alpha " + std::to_string(a.line.alpha) + " vs " + std::to_string(e.line.alpha));
    check(std::abs(a.line.d - e.line.d) <= tolerance, w + ".d " + std::to_string(a.line.d) + " vs " + std::to_string(e.line.d));
    if (!check(a.segments.size() == e.segments.size(), w + ".segments count")) continue;
    for (std::size_t j = 0; j < e.segments.size(); ++j) {
      const std::string s = w + ".segments[" + std::to_string(j) + "]";
      check((a.segments[j].first.p - e.segments[j].first.p).norm() <= tolerance, s + "[0] position");
      check((a.segments[j].second.p - e.segments[j].second.p).norm() <= tolerance, s + "[1] position");
      check(a.segments[j].first.type == e.segments[j].first.type, s + "[0] type");
      check(a.segments[j].second.type == e.segments[j].second.type, s + "[1] type");
    }
  }
  return ok;
}

}  // namespace hallway::testing
