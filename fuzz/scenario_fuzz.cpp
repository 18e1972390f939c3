// libFuzzer target: the scenario loader and validation (io::parse_scenario). Every input must
// end in a Scenario or in one ScenarioError whose message is one printable line; anything else
// (a crash, a sanitizer report, another exception, a hang, unbounded memory) is a finding.
// docs/fuzzing.md says how to run it.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "forage/io/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)forage::io::parse_scenario(text, "fuzz.yaml");
  } catch (const forage::io::ScenarioError& e) {
    for (const char c : std::string_view(e.what())) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u == 0x7f) {
        std::fprintf(stderr, "message is not one printable line: %s\n", e.what());
        std::abort();
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "escaped exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
