#pragma once
// The invariants of the models, as plain functions that return what is
// violated (no GoogleTest): the tests report them through GoogleTest
// (tests/testing/aos_checks.h, model_checks.h) and `hallway sweep` records
// them as the verdicts of its truth checks. One definition of each rule.

#include <string>
#include <vector>

#include "engine/aos/extract_aos.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway::testing {

// One broken invariant: `rule` a short stable name (e.g. "found-twice",
// "psm-invalid"), the key failures are counted by; `detail` the message for
// people, naming the element and its numbers.
struct Violation {
  std::string rule;
  std::string detail;
};

// ValidatePsm's verdict as a violation of rule "psm-invalid" (none when valid).
std::vector<Violation> PsmViolations(const Psm& psm);

// Every invariant of a star extracted from `psm` at `robot`; the rules are
// listed at ExpectAosInvariants (tests/testing/aos_checks.h). Empty when all hold.
std::vector<Violation> AosInvariantViolations(const Psm& psm, const Pose2& robot, const Aos& aos, const AosOptions& options = {});

}  // namespace hallway::testing
