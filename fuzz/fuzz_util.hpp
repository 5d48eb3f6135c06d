#pragma once
// What every libFuzzer harness of fuzz/ shares (fuzz/README.md): a per-process scratch tree
// that mirrors data/ (so a seed's relative paths, `model: ../models/scole.yaml` or
// `../../models/...`, resolve as in the repository), writing the input as a file there, and
// the one rule of every harness: an InputError is a normal outcome, anything else is a crash.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "scole/core/error.hpp"

namespace scole::fuzz {

namespace fs = std::filesystem;

/// The per-process scratch tree, made on first use and removed at exit:
///   ROOT/{models,configs,sweeps,reference} and ROOT/in/{models,configs,sweeps,reference}:
///   links to data/<dir>; ROOT/in/input/: the inputs, beside links to every file of
///   data/models and data/models/invalid (a model's relative `urdf: scole.urdf`).
/// ROOT is $SCOLE_FUZZ_TMPDIR, else /dev/shm (memory: no disk traffic per execution), else
/// $TMPDIR or /tmp, with scole-fuzz-<pid> appended.
class Scratch {
 public:
  static Scratch& Get() {
    static Scratch s;
    return s;
  }
  /// ROOT/in/input/<name>: where a harness writes its input.
  fs::path Input(const std::string& name) const { return input_ / name; }
  /// data/<relative> seen through the scratch tree (ROOT/in/input/../<relative>).
  fs::path Data(const std::string& relative) const { return input_.parent_path() / relative; }
  /// Writes `size` bytes to Input(name) (truncating) and returns its path.
  std::string Write(const std::string& name, const uint8_t* data, size_t size) const {
    const fs::path p = Input(name);
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
      std::abort();
    }
    return p.string();
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

 private:
  Scratch() {
    const fs::path data = fs::path(SCOLE_SOURCE_DIR) / "data";
    fs::path base;
    if (const char* t = std::getenv("SCOLE_FUZZ_TMPDIR"); t != nullptr && *t != '\0') {
      base = t;
    } else if (std::error_code ec; fs::is_directory("/dev/shm", ec) && access("/dev/shm", W_OK) == 0) {
      base = "/dev/shm";
    } else {
      base = fs::temp_directory_path();
    }
    root_ = base / ("scole-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    input_ = root_ / "in" / "input";
    fs::create_directories(input_);
    for (const char* dir : {"models", "configs", "sweeps", "reference"}) {
      fs::create_directory_symlink(data / dir, root_ / dir);
      fs::create_directory_symlink(data / dir, root_ / "in" / dir);
    }
    for (const fs::path& dir : {data / "models", data / "models" / "invalid"})
      for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_regular_file() && !fs::exists(input_ / entry.path().filename()))
          fs::create_symlink(entry.path(), input_ / entry.path().filename());
    std::atexit([] { Get().Remove(); });
  }
  void Remove() const {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  fs::path root_, input_;
};

/// Runs `f`; an InputError (the reader refusing the input) is the normal outcome. Any other
/// exception escapes to libFuzzer, which reports it as a crash (std::terminate -> abort), as
/// it does signals and sanitizer reports.
template <class F>
int Run(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace scole::fuzz
