#include "forage/validation/validate.hpp"

#include "forage/planning/params.hpp"
#include "forage/planning/registry.hpp"

namespace forage {

void validate(const Scenario& scenario) {
  validate_world(scenario);
  validate_planner(scenario.planner, scale_of(scenario));
}

}  // namespace forage
