// Regression tests of issue 11: inputs that once hung the loader, exhausted memory or printed
// unbounded messages. Each uses a small input that would hang or explode without the fix.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "forage/io/scenario_loader.hpp"
#include "test_support.hpp"

namespace forage::io {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_scenario(text, "f.yaml");
    return "accepted";
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("escaped: ") + e.what();
  }
}

// yaml-cpp 0.7.0's LoadAll loops forever on a stray ',' (its issue #1040).
TEST(InputLimits, StrayCommaIsAnErrorNotAHang) {
  EXPECT_EQ(error_of(","), "f.yaml:1:1: invalid yaml: unexpected ',' where a document should start");
  EXPECT_EQ(error_of("\n  ,"), "f.yaml:2:3: invalid yaml: unexpected ',' where a document should start");
  EXPECT_EQ(error_of("[a, b],"), "f.yaml:1:7: invalid yaml: unexpected ',' where a document should start");
  EXPECT_EQ(error_of("a: 1\n...\n,"), "f.yaml:3:1: invalid yaml: unexpected ',' where a document should start");
}

TEST(InputLimits, SecondDocumentIsStillNamed) {
  EXPECT_EQ(error_of("name: a\n---\nname: b\n"), "f.yaml:2:1: more than one yaml document: a file holds one scenario");
  EXPECT_EQ(error_of("---\n---\n"), "f.yaml:2:1: more than one yaml document: a file holds one scenario");
}

TEST(InputLimits, FileLargerThanTheLimitIsRefusedUnread) {
  const auto dir = test::temp_dir("input-limits");
  const auto file = dir / "big.yaml";
  {
    std::ofstream out(file, std::ios::binary);
    out << std::string(1000, '#');
  }
  EXPECT_EQ(read_text_file(file, 1000).size(), 1000u);
  try {
    (void)read_text_file(file, 999);
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": too large: more than 999 bytes");
  }
  std::filesystem::remove_all(dir);
}

// A device that never ends: read up to the limit, then refused.
TEST(InputLimits, EndlessDeviceEnds) {
  try {
    (void)load_scenario("/dev/zero");
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: too large: more than " + std::to_string(kMaxScenarioBytes) + " bytes");
  }
}

}  // namespace
}  // namespace forage::io
