// A run's output directory committed as a whole: one staging directory beside DIR, exchanged
// with DIR by renameat2(RENAME_EXCHANGE) (docs/results.md, "Guarantees"). Every path below DIR's
// parent is reached through directory file descriptors (openat, mkdirat, unlinkat with
// O_NOFOLLOW / AT_SYMLINK_NOFOLLOW), so a symlink planted under one of our names is never
// followed.
#include "scole/io/atomic_outputs.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <set>

#include "scole/core/error.hpp"
#include "scole/io/sha256.hpp"

namespace scole::io {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void FailOut(const std::string& where, const std::string& message) {
  throw InputError({where, 0, 0}, "-o", message);
}

std::string Errno() { return std::strerror(errno); }

/// An owned file descriptor.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  bool ok() const { return fd_ >= 0; }

 private:
  int fd_;
};

/// DIR resolved: its (canonical) parent and its name there.
struct Target {
  std::string parent, name;
  std::string Path() const { return (fs::path(parent) / name).string(); }
};

/// The directory DIR names: absolute, `.`/`..` resolved; a symlink the user made as DIR is
/// followed to its target (the user's own link), the parent is created and canonical.
Target Resolve(const std::string& dir) {
  if (dir.empty()) FailOut("-o ''", "an empty directory name (allowed: a directory path)");
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  if (ec) FailOut(dir, "cannot resolve the output directory: " + ec.message());
  if (!p.has_filename()) p = p.parent_path();
  if (fs::is_symlink(p, ec)) {
    p = fs::canonical(p, ec);
    if (ec) FailOut(dir, "the output directory is a symlink that does not resolve: " + ec.message());
  }
  if (!p.has_filename() || p == p.root_path()) FailOut(dir, "the output directory cannot be the root directory");
  fs::create_directories(p.parent_path(), ec);
  if (ec) FailOut(dir, "cannot create the output directory's parent: " + ec.message());
  const fs::path parent = fs::canonical(p.parent_path(), ec);
  if (ec) FailOut(dir, "cannot resolve the output directory's parent: " + ec.message());
  return {parent.string(), p.filename().string()};
}

Fd OpenDirAt(int at, const std::string& name) {
  return Fd(::openat(at, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
}

/// This host's name with only [A-Za-z0-9_] (a staging name's field; '-' separates fields).
std::string HostTag() {
  char host[256] = "";
  if (::gethostname(host, sizeof host - 1) != 0 || host[0] == '\0') return "host";
  std::string s;
  for (const char* c = host; *c && s.size() < 64; ++c)
    s += (std::isalnum(static_cast<unsigned char>(*c)) != 0) ? *c : '_';
  return s;
}

/// ".<name>.<kind>-": what our hidden siblings of `name` begin with (the name cut to 100
/// characters, so that the sibling's name stays within NAME_MAX).
std::string SiblingPrefix(const std::string& name, const char* kind) {
  return "." + name.substr(0, 100) + "." + kind + "-";
}

/// A fresh sibling name: the prefix, this host, this process and 64 random bits.
std::string FreshName(const std::string& prefix) {
  static thread_local std::mt19937_64 gen{std::random_device{}() ^ (static_cast<unsigned long long>(::getpid()) << 32)};
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(gen()));
  return prefix + HostTag() + "-" + std::to_string(::getpid()) + "-" + hex;
}

std::vector<std::string> Entries(int dirfd) {
  std::vector<std::string> names;
  const int dup = ::fcntl(dirfd, F_DUPFD_CLOEXEC, 0);
  if (dup < 0) return names;
  DIR* d = ::fdopendir(dup);
  if (!d) {
    ::close(dup);
    return names;
  }
  ::rewinddir(d);
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != "..") names.push_back(n);
  }
  ::closedir(d);
  return names;
}

/// Removes the tree `name` in `at` that this program made: directories recursed into without
/// following a symlink (a symlink inside is unlinked, never its target).
void RemoveTree(int at, const std::string& name, int depth = 0) {
  struct stat st {};
  if (::fstatat(at, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return;
  if (!S_ISDIR(st.st_mode) || depth > 8) {
    ::unlinkat(at, name.c_str(), 0);
    return;
  }
  {
    const Fd d = OpenDirAt(at, name);
    if (!d.ok()) return;
    for (const std::string& n : Entries(d.get())) RemoveTree(d.get(), n, depth + 1);
  }
  ::unlinkat(at, name.c_str(), AT_REMOVEDIR);
}

/// Where the host-pid-random tail of our hidden name `n` begins: after `prefix`, or with an
/// empty prefix after the last ".staging-" or ".tmp-" of a name that begins with '.'; npos
/// when `n` is not such a name.
std::size_t TailStart(const std::string& n, const std::string& prefix) {
  if (!prefix.empty()) return n.rfind(prefix, 0) == 0 ? prefix.size() : std::string::npos;
  if (n.empty() || n[0] != '.') return std::string::npos;
  for (const char* marker : {".staging-", ".tmp-"})
    if (const std::size_t at = n.rfind(marker); at != std::string::npos && at > 0) return at + std::strlen(marker);
  return std::string::npos;
}

/// Removes our hidden entries in `parent` that begin with `prefix` (any of ours when empty:
/// staging directories, temporary files) whose process is gone: made on this host by a pid
/// that no longer exists (kill(pid, 0): ESRCH), a directory or regular file owned by us,
/// never a symlink.
void CleanStale(int parent, const std::string& prefix) {
  const std::string host = HostTag();
  for (const std::string& n : Entries(parent)) {
    const std::size_t tail = TailStart(n, prefix);
    if (tail == std::string::npos) continue;
    const std::string rest = n.substr(tail);  // host-pid-random
    const std::size_t a = rest.rfind('-');
    const std::size_t b = a == std::string::npos || a == 0 ? std::string::npos : rest.rfind('-', a - 1);
    if (b == std::string::npos || rest.substr(0, b) != host) continue;
    const std::string pid_text = rest.substr(b + 1, a - b - 1);
    if (pid_text.empty() || pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid <= 0 || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    struct stat st {};
    if (::fstatat(parent, n.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || st.st_uid != ::geteuid()) continue;
    if (S_ISDIR(st.st_mode) || S_ISREG(st.st_mode)) RemoveTree(parent, n);
  }
}

/// A regular file in `at` read whole (never through a symlink), or nullopt.
std::optional<std::string> ReadAt(int at, const std::string& name) {
  const Fd f(::openat(at, name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK));
  struct stat st {};
  if (!f.ok() || ::fstat(f.get(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  std::string s;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(f.get(), buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::nullopt;
    if (n == 0) return s;
    s.append(buf, static_cast<std::size_t>(n));
  }
}

/// Creates `name` in `at` (never an existing path: O_EXCL, O_NOFOLLOW), writes `content`,
/// fsyncs it. Throws InputError (key "-o") naming `shown`.
void WriteAt(int at, const std::string& name, const std::string& content, const std::string& shown) {
  const Fd f(::openat(at, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
  if (!f.ok()) FailOut(shown, "cannot create the output file: " + Errno());
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(f.get(), content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) FailOut(shown, "cannot write the output file: " + Errno());
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(f.get()) != 0) FailOut(shown, "cannot write the output file (fsync): " + Errno());
}

/// The `i`-th element of the list at `path` of `j`, or null past its end.
const Json* Item(const Json& j, const std::string& path, int i) { return j.Find(path + "[" + std::to_string(i) + "]"); }

std::string TextAt(const Json& j, const std::string& path) {
  const Json* v = j.Find(path);
  return v ? v->Text() : std::string();
}

/// The names a manifest lists at `path` ("files", "earlier.files").
std::vector<std::string> ListedNames(const Json& manifest, const std::string& path) {
  std::vector<std::string> names;
  for (int i = 0; const Json* f = Item(manifest, path, i); ++i) names.push_back(TextAt(*f, "name"));
  return names;
}

/// One file of a manifest checked in `dirfd`: a regular file of the listed size (and SHA-256).
bool FileMatches(int dirfd, const Json& entry, bool digests, std::string* why) {
  const std::string name = TextAt(entry, "name");
  struct stat st {};
  if (name.empty() || name.find('/') != std::string::npos ||
      ::fstatat(dirfd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode)) {
    if (why) *why = "'" + name + "' is missing";
    return false;
  }
  if (Json(static_cast<double>(st.st_size)).Text() != TextAt(entry, "size")) {
    if (why) *why = "'" + name + "' has " + std::to_string(st.st_size) + " bytes, not " + TextAt(entry, "size");
    return false;
  }
  if (!digests) return true;
  const auto text = ReadAt(dirfd, name);
  if (!text || Sha256Hex(*text) != TextAt(entry, "sha256")) {
    if (why) *why = "'" + name + "' does not have the SHA-256 its manifest lists";
    return false;
  }
  return true;
}

/// How much of a manifest is checked: the names only (every entry of the directory is ours),
/// also the sizes, also the SHA-256 of each file.
enum class Check { kNames, kSizes, kDigests };

/// The manifest of the directory open as `dirfd` when it describes the directory: every entry
/// is listed in it and (kSizes, kDigests) every listed file is there as listed.
std::optional<Json> VerifyAt(int dirfd, Check check, std::string* why) {
  const auto text = ReadAt(dirfd, kManifestName);
  if (!text) {
    if (why) *why = "no manifest.json";
    return std::nullopt;
  }
  Json m;
  try {
    m = Json::Parse(*text, kManifestName);
  } catch (const InputError&) {
    if (why) *why = "manifest.json does not parse";
    return std::nullopt;
  }
  if (TextAt(m, "format") != "scole-sim result directory 1" || !m.Find("files[0]")) {
    if (why) *why = "manifest.json is not a scole-sim manifest";
    return std::nullopt;
  }
  std::set<std::string> listed{kManifestName};
  for (const char* list : {"files", "earlier.files"})
    for (int i = 0; const Json* f = Item(m, list, i); ++i) {
      if (check != Check::kNames && !FileMatches(dirfd, *f, check == Check::kDigests, why)) return std::nullopt;
      listed.insert(TextAt(*f, "name"));
    }
  for (const std::string& n : Entries(dirfd))
    if (!listed.count(n)) {
      if (why) *why = "'" + n + "' is not listed in manifest.json";
      return std::nullopt;
    }
  return m;
}

/// What DIR holds before a commit.
struct Existing {
  bool exists = false;
  std::optional<Json> manifest;  ///< a result directory: every entry is listed in it
  bool complete = false;         ///< and every listed file is there with its size
};

/// DIR is absent, an empty directory or a result directory; anything else is refused (a
/// user's files are never replaced).
Existing Inspect(int parent, const Target& t) {
  Existing e;
  struct stat st {};
  if (::fstatat(parent, t.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
    if (errno != ENOENT) FailOut(t.Path(), "cannot inspect the output directory: " + Errno());
    return e;
  }
  if (!S_ISDIR(st.st_mode)) FailOut(t.Path(), "the output path exists and is not a directory");
  e.exists = true;
  const Fd d = OpenDirAt(parent, t.name);
  if (!d.ok()) FailOut(t.Path(), "cannot open the output directory: " + Errno());
  if (::faccessat(parent, t.name.c_str(), W_OK | X_OK, AT_EACCESS) != 0)
    FailOut(t.Path(), "the output directory is not writable");
  if (Entries(d.get()).empty()) return e;
  std::string why;
  e.manifest = VerifyAt(d.get(), Check::kNames, &why);
  e.complete = e.manifest && VerifyAt(d.get(), Check::kSizes, nullptr);
  if (!e.manifest)
    FailOut(t.Path(), "the output directory is not empty and not a scole-sim result directory (" + why +
                          "); a run replaces its output directory as a whole and never deletes other files: "
                          "choose another -o, or empty the directory");
  return e;
}

/// A fresh staging directory beside DIR (mkdirat: never an existing path), open.
std::pair<std::string, Fd> MakeStaging(int parent, const Target& t) {
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::string name = FreshName(SiblingPrefix(t.name, "staging"));
    if (::mkdirat(parent, name.c_str(), 0777) != 0) {
      if (errno == EEXIST) continue;
      FailOut(t.Path(), "cannot write beside the output directory (in " + t.parent + "): " + Errno());
    }
    Fd fd = OpenDirAt(parent, name);
    if (!fd.ok()) FailOut(t.Path(), "cannot open the staging directory: " + Errno());
    return {name, std::move(fd)};
  }
  FailOut(t.Path(), "cannot find a fresh staging name beside the output directory");
}

Fd OpenParent(const Target& t) {
  Fd p(::open(t.parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!p.ok()) FailOut(t.Path(), "cannot open the output directory's parent: " + Errno());
  return p;
}

void CheckNames(const std::vector<std::pair<std::string, std::string>>& files) {
  std::set<std::string> seen;
  for (const auto& [name, content] : files) {
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos || name == kManifestName)
      throw InputError({name, 0, 0}, "output", "not an output file name (a plain name, not manifest.json)");
    if (!seen.insert(name).second)
      throw InputError({name, 0, 0}, "output", "two outputs of the run have the same file name; nothing was written");
  }
}

Json FileEntry(const std::string& name, const std::string& content) {
  Json f = Json::Object();
  f["name"] = name;
  f["size"] = static_cast<double>(content.size());
  f["sha256"] = Sha256Hex(content);
  return f;
}

/// A failure's commit: links (else copies) the earlier result's files from `old` into the
/// staging directory and returns the manifest's `earlier` object (null when there is none).
Json KeepEarlier(const Existing& e, int oldfd, int staging, const std::set<std::string>& taken, const Target& t) {
  if (!e.manifest || !e.complete) return Json();  // a damaged earlier result is not kept
  const Json& m = *e.manifest;
  const bool ok = TextAt(m, "status") == "ok";
  if (!ok && !m.Find("earlier")) return Json();
  const std::string base = ok ? "" : "earlier.";
  Json earlier = Json::Object();
  earlier["status"] = "ok";
  if (const Json* in = m.Find(base + "inputs")) earlier["inputs"] = *in;
  Json files = Json::Array();
  for (int i = 0; const Json* f = Item(m, base + "files", i); ++i) {
    const std::string name = TextAt(*f, "name");
    if (taken.count(name)) continue;
    if (::linkat(oldfd, name.c_str(), staging, name.c_str(), 0) != 0) {
      const auto text = ReadAt(oldfd, name);
      if (!text) FailOut(t.Path(), "cannot keep the earlier result's " + name);
      WriteAt(staging, name, *text, t.Path());
    }
    files.Push(*f);
  }
  earlier["files"] = std::move(files);
  return earlier;
}

/// Puts the staging directory in DIR's place: exchanged with DIR when it exists, else renamed
/// (never over a DIR made meanwhile). Returns the name in `parent` that now holds the old tree
/// (empty: there was none).
std::string Swap(int parent, const std::string& staging, const Target& t, bool exists) {
  if (exists) {
    if (::renameat2(parent, staging.c_str(), parent, t.name.c_str(), RENAME_EXCHANGE) == 0) return staging;
    if (errno != EINVAL && errno != ENOSYS)
      FailOut(t.Path(), "cannot exchange the staging directory with the output directory: " + Errno());
    // A file system without RENAME_EXCHANGE: DIR is moved aside first (for an instant a
    // reader finds no DIR, never a mix), then the staging directory takes its name.
    const std::string aside = FreshName(SiblingPrefix(t.name, "staging"));
    if (::renameat(parent, t.name.c_str(), parent, aside.c_str()) != 0)
      FailOut(t.Path(), "cannot move the old output directory aside: " + Errno());
    if (::renameat(parent, staging.c_str(), parent, t.name.c_str()) != 0) {
      const std::string e = Errno();
      ::renameat(parent, aside.c_str(), parent, t.name.c_str());
      FailOut(t.Path(), "cannot rename the staging directory into place: " + e);
    }
    return aside;
  }
  if (::renameat2(parent, staging.c_str(), parent, t.name.c_str(), RENAME_NOREPLACE) == 0) return "";
  if (errno == EEXIST || errno == ENOTEMPTY) FailOut(t.Path(), "the output directory appeared during the commit");
  if ((errno != EINVAL && errno != ENOSYS) || ::renameat(parent, staging.c_str(), parent, t.name.c_str()) != 0)
    FailOut(t.Path(), "cannot rename the staging directory into place: " + Errno());
  return "";
}

/// Removes the old tree after the swap: only what its manifest listed (a file someone added
/// meanwhile is kept, the tree then renamed to .<name>.unlisted-...).
void RemoveOld(int parent, const std::string& old, const Existing& e, const Target& t) {
  {
    const Fd d = OpenDirAt(parent, old);
    if (!d.ok()) return;
    if (e.manifest) {
      for (const char* list : {"files", "earlier.files"})
        for (const std::string& n : ListedNames(*e.manifest, list)) ::unlinkat(d.get(), n.c_str(), 0);
      ::unlinkat(d.get(), kManifestName, 0);
    }
  }
  if (::unlinkat(parent, old.c_str(), AT_REMOVEDIR) != 0)
    ::renameat(parent, old.c_str(), parent, FreshName(SiblingPrefix(t.name, "unlisted")).c_str());
}

}  // namespace

void AtomicOutputs::Add(const std::string& name, std::string content) { files_.emplace_back(name, std::move(content)); }

void AtomicOutputs::SetInputs(std::string digest, Json files) {
  inputs_digest_ = std::move(digest);
  inputs_files_ = std::move(files);
}

void AtomicOutputs::Commit() const {
  CheckNames(files_);
  const Target t = Resolve(dir_);
  const Fd parent = OpenParent(t);
  if (clean_stale_) CleanStale(parent.get(), SiblingPrefix(t.name, "staging"));
  const Existing old = Inspect(parent.get(), t);
  auto [staging, sfd] = MakeStaging(parent.get(), t);
  try {
    Json m = Json::Object();
    m["format"] = "scole-sim result directory 1";
    m["status"] = status_;
    Json inputs = Json::Object();
    inputs["sha256"] = inputs_digest_;
    inputs["files"] = inputs_files_;
    m["inputs"] = std::move(inputs);
    Json files = Json::Array();
    std::set<std::string> taken;
    for (std::size_t i = 0; i < files_.size(); ++i) {
      const auto& [name, content] = files_[i];
      WriteAt(sfd.get(), name, content, (fs::path(t.Path()) / name).string());
      files.Push(FileEntry(name, content));
      taken.insert(name);
      if (i + 1 == (files_.size() + 1) / 2) FaultPoint("kill-during-write");
    }
    m["files"] = std::move(files);
    if (keep_earlier_ && old.exists) {
      const Fd oldfd = OpenDirAt(parent.get(), t.name);
      Json earlier = KeepEarlier(old, oldfd.get(), sfd.get(), taken, t);
      if (earlier.Find("files")) m["earlier"] = std::move(earlier);
    }
    WriteAt(sfd.get(), kManifestName, m.Dump(), (fs::path(t.Path()) / kManifestName).string());
    if (::fsync(sfd.get()) != 0) FailOut(t.Path(), "cannot write the staging directory (fsync): " + Errno());
  } catch (...) {
    RemoveTree(parent.get(), staging);
    throw;
  }
  FaultPoint("kill-before-swap");
  std::string swapped;
  try {
    swapped = Swap(parent.get(), staging, t, old.exists);
  } catch (...) {
    RemoveTree(parent.get(), staging);
    throw;
  }
  ::fsync(parent.get());
  FaultPoint("kill-after-swap");
  if (!swapped.empty()) RemoveOld(parent.get(), swapped, old, t);
}

void CheckOutputDir(const std::string& dir, bool clean_stale) {
  const Target t = Resolve(dir);
  const Fd parent = OpenParent(t);
  if (clean_stale) CleanStale(parent.get(), SiblingPrefix(t.name, "staging"));
  Inspect(parent.get(), t);
  auto [probe, fd] = MakeStaging(parent.get(), t);  // the parent takes a staging directory
  ::unlinkat(parent.get(), probe.c_str(), AT_REMOVEDIR);
}

void RemoveStaleStaging(const std::string& dir) {
  const Fd d(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (d.ok()) CleanStale(d.get(), "");
}

void CheckWritableDirectory(const std::string& dir) {
  const Target t = Resolve(dir);
  const Fd parent = OpenParent(t);
  if (::mkdirat(parent.get(), t.name.c_str(), 0777) != 0 && errno != EEXIST)
    FailOut(t.Path(), "cannot create the output directory: " + Errno());
  const Fd d = OpenDirAt(parent.get(), t.name);
  if (!d.ok()) FailOut(t.Path(), "the output path is not a directory (or cannot be opened): " + Errno());
  const std::string probe = FreshName(SiblingPrefix("probe", "staging"));
  if (::mkdirat(d.get(), probe.c_str(), 0777) != 0) FailOut(t.Path(), "the output directory is not writable: " + Errno());
  ::unlinkat(d.get(), probe.c_str(), AT_REMOVEDIR);
}

std::optional<Json> VerifiedManifest(const std::string& dir, bool digests, std::string* why) {
  const Fd d(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!d.ok()) {
    if (why) *why = "no directory";
    return std::nullopt;
  }
  return VerifyAt(d.get(), digests ? Check::kDigests : Check::kSizes, why);
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const Target t = Resolve(path);
  const Fd parent = OpenParent(t);
  const std::string prefix = SiblingPrefix(t.name, "tmp");
  CleanStale(parent.get(), prefix);
  const std::string tmp = FreshName(prefix);
  try {
    WriteAt(parent.get(), tmp, content, t.Path());
    if (::renameat(parent.get(), tmp.c_str(), parent.get(), t.name.c_str()) != 0)
      FailOut(t.Path(), "cannot rename the file into place: " + Errno());
  } catch (...) {
    ::unlinkat(parent.get(), tmp.c_str(), 0);
    throw;
  }
  ::fsync(parent.get());
}

void FaultPoint(const char* stage) {
  const char* fault = std::getenv("SCOLE_SIM_FAULT");
  if (fault && std::strcmp(fault, stage) == 0) std::raise(SIGKILL);
}

}  // namespace scole::io
