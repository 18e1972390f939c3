#pragma once
// What every fuzz target checks of a call into forage: bad input may only end as a ScenarioError
// whose message is one printable line; any other exception escaping is a finding.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "forage/io/scenario_loader.hpp"

namespace forage::fuzz {

template <class Body>
int guarded(Body&& body) {
  try {
    body();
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

}  // namespace forage::fuzz
