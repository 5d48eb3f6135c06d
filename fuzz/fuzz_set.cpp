// libFuzzer harness: the `--set KEY=VALUE` override parser (io::ParseSetArgument) and the
// overrides applied to a bundled scenario and its model (sim::LoadScenario with overrides, as
// `scole-sim CONFIG --set ...` does). Input: the first byte picks the scenario (`0`..`4`, any byte modulo 5), each following
// non-empty line is one --set argument (at most 8).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_util.hpp"
#include "scole/io/config_override.hpp"
#include "scole/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Bundled scenarios of different kinds: quasi-modal roll with actuators (SCOLE, ft-slug-s),
  // laboratory modes, an SI hub with sensors, pointing and loads, an orbit, a sampled maneuver.
  static constexpr std::array<const char*, 5> kBases = {
      "configs/scole-roll30-actuators.yaml", "configs/scole-lab.yaml", "configs/hub-slew45.yaml",
      "configs/scole-orbit.yaml", "configs/scole-roll30-sampled.yaml"};
  if (size == 0) return 0;
  const std::string base = scole::fuzz::Scratch::Get().Data(kBases[static_cast<uint8_t>(data[0] - '0') % kBases.size()]).string();
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  constexpr size_t kMaxOverrides = 8;
  return scole::fuzz::Run([&] {
    std::vector<scole::io::ConfigOverride> overrides;
    size_t start = 0;
    while (start <= text.size() && overrides.size() < kMaxOverrides) {
      const size_t end = std::min(text.find('\n', start), text.size());
      if (end > start)  // an empty line (a trailing newline) is no argument
        overrides.push_back(scole::io::ParseSetArgument(std::string(text.substr(start, end - start))));
      start = end + 1;
    }
    static_cast<void>(scole::sim::LoadScenario(base, overrides));
  });
}
