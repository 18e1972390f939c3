#pragma once
// Helpers that several planners share, each a pure function of what the robot senses and its
// scale: how fast to drive near obstacles, and how much room a moving obstacle needs. bfo and
// swbfo, bug2 and tangentbug all cap their speed with regulated_speed().

#include "forage/planning/scale.hpp"
#include "forage/sensing/observation.hpp"

namespace forage {

/// A speed cap from the body's clearance to what it senses (Nav2 RPP's proximity regulation):
/// top speed beyond one body diameter, down to 15% of it at contact. Slower near obstacles, the
/// turn towards a new target sweeps the body less far sideways [m/s].
double regulated_speed(const Observation& obs, const Scale& scale);

/// The extra clearance kept from a moving obstacle (another robot, say): the distance it covers
/// in one body time (diameter / top speed: 0.5 s for the reference robot), about the time the
/// robot takes to drive to a candidate [m].
double moving_allowance(const SensedObstacle& o, const Scale& scale);

}  // namespace forage
