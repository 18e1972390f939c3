// forage's conformance suite on the straight planner, registered by this program itself.

#include <forage/testing/conformance.hpp>
#include <gtest/gtest.h>

#include "straight_planner.hpp"

FORAGE_PLANNER_CONFORMANCE(Straight, "straight", "straight[clearance=3,speed=1]");

int main(int argc, char** argv) {
  forage::register_planner(custom::straight_registration());
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
