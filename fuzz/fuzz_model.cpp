// libFuzzer harness: the model file reader (io::LoadModel, docs/model-format.md). The input is
// written as a model file beside links to data/models (its relative rigid_parts.urdf resolve)
// and read through the path API, so the file reading is exercised too.
#include <cstddef>
#include <cstdint>

#include "fuzz_util.hpp"
#include "scole/io/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = scole::fuzz::Scratch::Get().Write("model.yaml", data, size);
  return scole::fuzz::Run([&] { static_cast<void>(scole::io::LoadModel(path)); });
}
