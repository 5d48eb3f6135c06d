#pragma once
/// @file build_cache.hpp
/// What consecutive runs in one process share: the parsed model file and what is built from it
/// (the spacecraft with its inertia integrals, the quasi-modal basis, the first-order
/// operators, the single-axis matrices of a maneuver axis), each keyed by everything it is
/// built from: the model file's path and text, the environment's kind and gravity, the
/// stiffening, modes and damping of the simulation, the maneuver's axis and point. Sweep cases
/// that differ only in the maneuver profile, the actuation or the solver settings build these
/// once per process. The same code runs on the same inputs either way, so results are
/// bit-identical with and without a cache (tests/cli/check_sweep.py compares a case with
/// its standalone run). Files a model names (meshes, URDF) are read when the model file is
/// first parsed.
///
/// One per process, shared by all its threads (a sweep's workers; each MPI rank has its own):
/// thread-safe. The entries are immutable models (an operator's evaluation writes into a Data
/// workspace of the caller's, first_order.hpp), so threads use one entry at the same time. An
/// entry being built by one thread is waited for by another asking for the same key, not built
/// twice; entries under different keys are built concurrently. Keeps the `capacity` most
/// recently used entries (an evicted one lives on while a run holds it).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <typeinfo>

namespace scole::sim {

/// A thread-safe cache of immutable build products, keyed by type and text.
class BuildCache {
 public:
  /// Keeps at most `capacity` entries (least recently used evicted first).
  explicit BuildCache(int capacity = 16);
  ~BuildCache();
  BuildCache(const BuildCache&) = delete;
  BuildCache& operator=(const BuildCache&) = delete;

  /// The entry of type T under `key`, built by `build()` (returning std::shared_ptr<const T>)
  /// when absent, outside the cache's lock; a thread asking for an entry another is building
  /// waits for it. An exception from `build` passes through and stores nothing (a thread that
  /// waited then builds the entry itself). `build` must not ask for its own key.
  template <class T, class Build>
  std::shared_ptr<const T> Get(const std::string& key, Build&& build) {
    return std::static_pointer_cast<const T>(
        FindOrBuild(typeid(T), key, [&build]() -> std::shared_ptr<const void> { return build(); }));
  }

  /// Entries found (waits for another thread's build included) and built, so far.
  long hits() const;
  long misses() const;
  /// How often entries of each type were built (or their build tried), by the type's
  /// std::type_info::name().
  std::map<std::string, long> builds() const;

 private:
  std::shared_ptr<const void> FindOrBuild(const std::type_info& type, const std::string& key,
                                          const std::function<std::shared_ptr<const void>()>& build);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scole::sim
