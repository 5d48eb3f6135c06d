// libFuzzer harness: the sweep file reader (sweep::LoadSweep, docs/config.md "Sweeps"): the
// file, its base scenario's YAML and the expansion into cases. The input is written as a sweep
// file below links to data/ (`base: ../configs/...` resolves) and read by path.
#include <cstddef>
#include <cstdint>

#include "fuzz_util.hpp"
#include "scole/sweep/sweep_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = scole::fuzz::Scratch::Get().Write("sweep.yaml", data, size);
  return scole::fuzz::Run([&] { static_cast<void>(scole::sweep::LoadSweep(path)); });
}
