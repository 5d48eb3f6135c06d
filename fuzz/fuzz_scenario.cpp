// libFuzzer harness: the scenario reader (sim::LoadScenario, docs/config.md), with the model and
// reference files it names. The input is written as a scenario file two levels below links to
// data/ (`model: ../models/...` and `../../models/...` both resolve) and read by path.
#include <cstddef>
#include <cstdint>

#include "fuzz_util.hpp"
#include "scole/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = scole::fuzz::Scratch::Get().Write("scenario.yaml", data, size);
  return scole::fuzz::Run([&] { static_cast<void>(scole::sim::LoadScenario(path)); });
}
