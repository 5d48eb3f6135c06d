#pragma once
/// @file atomic_outputs.hpp
/// A run's output directory committed as a whole (docs/results.md, "Guarantees"): the complete
/// result is written into one fresh staging directory beside DIR, with DIR/manifest.json (the
/// files, their sizes and SHA-256, the digest of the run's resolved inputs) written last, and
/// then exchanged with DIR in one atomic rename (Linux renameat2 RENAME_EXCHANGE). A reader of
/// DIR sees the old complete result or the new one, never a mix, never an earlier run's files.
/// Only a directory that is absent, empty, or a result directory (every entry listed in its
/// manifest) is replaced, so a user's files are never deleted; symlinks that scole-sim did not
/// create are never followed.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scole/io/json.hpp"

namespace scole::io {

/// The name of the manifest inside a result directory.
inline constexpr const char* kManifestName = "manifest.json";

/// The files of one run, committed to DIR as a whole by Commit().
class AtomicOutputs {
 public:
  explicit AtomicOutputs(std::string dir) : dir_(std::move(dir)) {}
  /// One file of the run: a plain name (no '/', not "manifest.json").
  void Add(const std::string& name, std::string content);
  /// The run's resolved inputs, recorded in the manifest: their digest (hex SHA-256) and a
  /// list of what went into it ({"path", "size", "sha256"} objects).
  void SetInputs(std::string digest, Json files);
  /// The run's status as the manifest records it: "ok" (default), or a failure ("input_error",
  /// "numerical_failure": the files are error.json and what goes with it).
  void SetStatus(std::string status) { status_ = std::move(status); }
  /// A failure's commit: the files of an earlier successful result in DIR (its manifest's
  /// `files`, verified by size) are kept beside the new ones (hard links, else copies) and
  /// listed under the manifest's `earlier`.
  void KeepEarlierResult() { keep_earlier_ = true; }
  /// Leaves stale staging directories beside DIR to the caller (a sweep removes those of its
  /// whole DIR once, RemoveStaleStaging, instead of listing DIR at every case's commit).
  void SkipStaleCleanup() { clean_stale_ = false; }
  /// Writes every file and the manifest into a staging directory beside DIR, fsyncs them and
  /// swaps it with DIR (created when absent), then removes the old tree (only the files its
  /// manifest lists). Before touching DIR: duplicate or malformed names throw InputError (key
  /// "output"); a DIR that cannot be written, or that holds files of its own, throws
  /// InputError (key "-o").
  void Commit() const;

 private:
  std::string dir_, status_ = "ok", inputs_digest_;
  Json inputs_files_ = Json::Array();
  bool keep_earlier_ = false, clean_stale_ = true;
  std::vector<std::pair<std::string, std::string>> files_;
};

/// Before a run: DIR can be committed (its parent is created and writable, DIR is absent,
/// empty or a result directory). Removes stale staging directories of dead processes of this
/// host beside DIR (unless `clean_stale` is false). Throws InputError (key "-o") naming the
/// problem.
void CheckOutputDir(const std::string& dir, bool clean_stale = true);

/// Removes every stale staging directory and temporary file of ours in `dir` (as Commit does
/// beside its DIR): once per sweep, for all its case directories.
void RemoveStaleStaging(const std::string& dir);

/// Before a sweep: `dir` (a sweep's DIR, which holds case directories and sweep.csv) is or can
/// be created as a directory and takes a new entry. Throws InputError (key "-o").
void CheckWritableDirectory(const std::string& dir);

/// DIR's manifest when DIR is a complete result directory: the manifest parses, and every
/// file it lists exists as a regular file of that size (with `digests`, also of that SHA-256)
/// and DIR holds nothing else. Otherwise nullopt, and `why` (if given) says what is wrong.
std::optional<Json> VerifiedManifest(const std::string& dir, bool digests, std::string* why = nullptr);

/// Replaces the file `path` atomically: writes a fresh temporary file beside it (never
/// following an existing path), fsyncs it and renames it over `path`. Throws InputError
/// (key "-o").
void WriteFileAtomically(const std::string& path, const std::string& content);

/// The test-only fault hook (docs/results.md, "Guarantees"): when the environment variable
/// SCOLE_SIM_FAULT equals `stage` ("kill-during-write", "kill-before-swap",
/// "kill-after-swap"), the process sends itself SIGKILL. Never set outside tests.
void FaultPoint(const char* stage);

}  // namespace scole::io
