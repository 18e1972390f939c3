// libFuzzer target: the run-directory reader behind `forage plot` (io::parse_run_files) and, for
// a run it accepts, the figures drawn from it (SVG, the smallest width). The input is the three
// files of a run directory separated by NUL bytes: summary.json, scenario.yaml, trajectory.csv.
// Every input must end in figures or in one ScenarioError of one printable line.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "forage/io/figures.hpp"
#include "forage/io/run_reader.hpp"
#include "fuzz_guard.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string_view parts[3];
  for (int k = 0; k < 3; ++k) {
    const std::size_t nul = k < 2 ? text.find('\0') : std::string_view::npos;
    parts[k] = text.substr(0, nul);
    text = nul == std::string_view::npos ? std::string_view() : text.substr(nul + 1);
  }
  return forage::fuzz::guarded([&] {
    const forage::io::RunRecord run = forage::io::parse_run_files(
        {.summary_json = parts[0], .scenario_yaml = parts[1], .trajectory_csv = parts[2]});
    for (const forage::io::Figure f : forage::io::kAllFigures) {
      (void)forage::io::render_figure(f, forage::io::ImageFormat::Svg, run.scenario, run.trace, {.width = 400});
    }
  });
}
