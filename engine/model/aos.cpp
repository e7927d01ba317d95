#include "engine/model/aos.h"

namespace hallway {

bool IsNavigable(OpportunityType type) { return type != OpportunityType::kUnnavigable; }

PathDirection Opposite(PathDirection d) {
  return d == PathDirection::kPlus ? PathDirection::kMinus : PathDirection::kPlus;
}

bool Aos::AtPlace() const {
  if (opportunities.size() != 2) return true;
  const Opportunity& a = opportunities[0];
  const Opportunity& b = opportunities[1];
  const bool on_path = IsNavigable(a.type) && IsNavigable(b.type) && a.path == b.path && a.direction != b.direction;
  return !on_path;
}

const char* ToString(OpportunityType type) {
  switch (type) {
    case OpportunityType::kObserved: return "observed";
    case OpportunityType::kPartiallyObserved: return "partially_observed";
    case OpportunityType::kUnnavigable: return "unnavigable";
    case OpportunityType::kPotential: return "potential";
    case OpportunityType::kBeginning: return "beginning";
    case OpportunityType::kExiting: return "exiting";
  }
  return "?";
}

std::optional<OpportunityType> OpportunityTypeFromString(std::string_view name) {
  for (auto t : {OpportunityType::kObserved, OpportunityType::kPartiallyObserved, OpportunityType::kUnnavigable,
                 OpportunityType::kPotential, OpportunityType::kBeginning, OpportunityType::kExiting})
    if (name == ToString(t)) return t;
  return std::nullopt;
}

const char* ToString(PathDirection d) { return d == PathDirection::kPlus ? "+" : "-"; }

}  // namespace hallway
