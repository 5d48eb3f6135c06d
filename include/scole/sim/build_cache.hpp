#pragma once
/// @file build_cache.hpp
/// What consecutive runs in one worker share: the parsed model file and what is built from it
/// (the spacecraft with its inertia integrals, the quasi-modal basis, the first-order
/// operators, the single-axis matrices of a maneuver axis), each keyed by everything it is
/// built from: the model file's path and text, the environment's kind and gravity, the
/// stiffening, modes and damping of the simulation, the maneuver's axis and point. Sweep cases
/// that differ only in the maneuver profile, the actuation or the solver settings build these
/// once per worker. The same code runs on the same inputs either way, so results are
/// bit-identical with and without a cache (tests/cli/check_sweep.py compares a case with
/// its standalone run). Files a model names (meshes, URDF) are read when the model file is
/// first parsed.
///
/// One per thread (a sweep's worker thread or MPI rank): not thread-safe, since the cached
/// operators keep workspaces. Keeps the `capacity` most recently used entries.
#include <memory>
#include <string>
#include <typeinfo>

namespace scole::sim {

class BuildCache {
 public:
  explicit BuildCache(int capacity = 16);
  ~BuildCache();
  BuildCache(const BuildCache&) = delete;
  BuildCache& operator=(const BuildCache&) = delete;

  /// The entry of type T under `key`, built by `build()` (returning std::shared_ptr<const T>)
  /// when absent. An exception from `build` passes through and stores nothing.
  template <class T, class Build>
  std::shared_ptr<const T> Get(const std::string& key, Build&& build) {
    const std::string k = std::string(typeid(T).name()) + '\n' + key;
    if (auto found = Find(k)) return std::static_pointer_cast<const T>(found);
    std::shared_ptr<const T> made = build();
    Store(k, made);
    return made;
  }

  long hits() const;
  long misses() const;

 private:
  std::shared_ptr<const void> Find(const std::string& key);
  void Store(const std::string& key, std::shared_ptr<const void> value);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scole::sim
