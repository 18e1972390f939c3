// libFuzzer target: the scenario loader and validation (io::parse_scenario). Every input must
// end in a Scenario or in one ScenarioError whose message is one printable line; anything else
// (a crash, a sanitizer report, another exception, a hang, unbounded memory) is a finding.
// docs/fuzzing.md says how to run it.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "forage/io/scenario_loader.hpp"
#include "fuzz_guard.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return forage::fuzz::guarded([&] { (void)forage::io::parse_scenario(text, "fuzz.yaml"); });
}
