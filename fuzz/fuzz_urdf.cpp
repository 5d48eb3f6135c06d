// libFuzzer harness: the URDF reader (rigid_parts.urdf of a model, docs/model-format.md): urdfdom's
// XML parse and the conversion of its links, joints, inertials and meshes into the model's
// units. It calls src/io's private entry point directly (the harness is part of the tree, not
// a user of the installed interface), so no YAML is parsed per execution; the model-file
// harness reaches the same code through rigid_parts.urdf.
#include <cstddef>
#include <cstdint>

#include "../src/io/urdf_reader.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = scole::fuzz::Scratch::Get().Write("rigid-parts.urdf", data, size);
  // Alternate the two unit systems on the input's length: the conversion is part of the reader.
  const scole::UnitSystem* units = scole::FindUnitSystem(size % 2 == 0 ? "SI" : "ft-slug-s");
  return scole::fuzz::Run([&] {
    static_cast<void>(scole::io::detail::ReadUrdfRigidParts(path, *units, {"fuzz-model.yaml", 1, 1},
                                                            "rigid_parts.urdf"));
  });
}
