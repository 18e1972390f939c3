// Issue 11.2: far points and huge windows are clamped before any cast, and one view maps a
// bounded number of cells.
#include <gtest/gtest.h>

#include "forage/planning/memory_map.hpp"

namespace forage {
namespace {

TEST(MemoryMapRange, FarPointsClampToTheGrid) {
  const MemoryMap map({{-50.0, -50.0}, {50.0, 50.0}}, 0.5);
  EXPECT_EQ(map.cell_of({-1e300, 1e300}), std::make_pair(0, 199));
  EXPECT_EQ(map.cell_of({1e15, -1e15}), std::make_pair(199, 0));
}

TEST(MemoryMapRange, SeeIsBoundedByTheViewNotTheRange) {
  MemoryMap map({{-1e6, -1e6}, {1e6, 1e6}}, 0.5);
  std::vector<MapCell> fresh;
  map.see({0.0, 0.0}, 1e6, &fresh);
  // The disc of kMaxViewCells cells, not the 4e6 x 4e6 cells of the arena.
  const double cells = 3.1416 * MemoryMap::kMaxViewCells * MemoryMap::kMaxViewCells;
  EXPECT_NEAR(static_cast<double>(fresh.size()), cells, 0.01 * cells);
}

TEST(MemoryMapRange, HugeWindowCoversTheArenaOnly) {
  MemoryMap map({{-50.0, -50.0}, {50.0, 50.0}}, 0.5);
  GoalField field;
  field.compute(map, {40.0, 40.0}, {-40.0, -40.0}, {}, FieldRule::Plan, 3.0, 4.0, 16.0, 1e300);
  EXPECT_TRUE(field.covers({49.9, -49.9}));
  EXPECT_NEAR(field.at({-40.0, -40.0}), 80.0 * std::sqrt(2.0), 1.0);
}

}  // namespace
}  // namespace forage
