// Issue 11.8: a --seed is read as in the file: decimal, at most 2^64 - 1.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace forage {
namespace {

const std::string kForage = FORAGE_BINARY;

TEST(Flags, SeedIsADecimalUint64) {
  const auto dir = test::temp_dir("seed");
  const std::string run = kForage + " run " + test::thesis_file("s1-one-static") + " --planner apf --out " +
                          (dir / "r").string() + " --seed ";
  for (const char* bad : {"0x10", "18446744073709551616", "-1", "1e3", "' 1'", "''"}) {
    const auto r = test::run_command(run + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  const auto r = test::run_command(run + "18446744073709551615");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("seed 18446744073709551615"), std::string::npos) << r.out;
  EXPECT_EQ(test::run_command(kForage + " generate forest --seed 0x1 --out " + (dir / "g.yaml").string()).status, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace forage
