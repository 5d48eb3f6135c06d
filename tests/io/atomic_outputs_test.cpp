// io::AtomicOutputs (a run's output directory committed as a whole), its manifest, the
// stale-staging cleanup, and io::Sha256Hex against the FIPS 180-4 test vectors.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "io_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/io/atomic_outputs.hpp"
#include "scole/io/sha256.hpp"

namespace scole::io {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::set<std::string> Listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// This host's name as staging names carry it (atomic_outputs.cpp: [A-Za-z0-9_] only).
std::string HostTag() {
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  std::string s;
  for (const char* c = host; *c && s.size() < 64; ++c) s += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
  return s.empty() ? "host" : s;
}

/// The pid of a process that has exited (a child reaped at once).
pid_t DeadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

void Commit(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  AtomicOutputs out(dir.string());
  for (const auto& [name, content] : files) out.Add(name, content);
  out.SetInputs("ab12", Json::Array());
  out.Commit();
}

TEST(io_Sha256, KnownVectors) {  // FIPS 180-4 / NIST CSRC examples
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

class io_AtomicOutputs : public test::ScratchDir {};

TEST_F(io_AtomicOutputs, SameDigestFromAFile) {
  const std::string path = Write("in.txt", "abc");
  const auto d = Sha256OfFile(path);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->sha256, Sha256Hex("abc"));
  EXPECT_EQ(d->size, 3u);
  EXPECT_FALSE(Sha256OfFile(dir_.string()));  // a directory is not a regular file
}

TEST_F(io_AtomicOutputs, NothingAppearsBeforeCommitAndNoTemporariesAfter) {
  const fs::path out = dir_ / "results" / "run1";
  AtomicOutputs files(out.string());
  files.Add("summary.json", "{}\n");
  files.Add("modes.csv", "mode\n1\n");
  EXPECT_FALSE(fs::exists(dir_ / "results"));
  files.Commit();
  EXPECT_EQ(Listing(out), (std::set<std::string>{"summary.json", "modes.csv", "manifest.json"}));
  EXPECT_EQ(Listing(dir_ / "results"), (std::set<std::string>{"run1"}));  // no staging directory left
  EXPECT_EQ(ReadFile(out / "modes.csv"), "mode\n1\n");
  const auto m = VerifiedManifest(out.string(), true);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->Find("status")->Text(), "ok");
  EXPECT_EQ(m->Find("files[0].name")->Text(), "summary.json");
  EXPECT_EQ(m->Find("files[0].sha256")->Text(), Sha256Hex("{}\n"));
}

// The second run's directory replaces the first one whole: a file only the first wrote is gone.
TEST_F(io_AtomicOutputs, ReplacesTheWholeDirectory) {
  const fs::path out = dir_ / "out";
  Commit(out, {{"summary.json", "old and longer\n"}, {"matrices-t1.0000-M.mtx", "M\n"}});
  Commit(out, {{"summary.json", "new\n"}});
  EXPECT_EQ(Listing(out), (std::set<std::string>{"summary.json", "manifest.json"}));
  EXPECT_EQ(ReadFile(out / "summary.json"), "new\n");
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"out"}));
}

TEST_F(io_AtomicOutputs, BinaryContentIsWrittenExactly) {
  const std::string content("a\r\nb\0c", 6);
  Commit(dir_ / "o", {{"data.bin", content}});
  EXPECT_EQ(ReadFile(dir_ / "o" / "data.bin"), content);
}

// A directory that is not a result directory (-o . or -o $HOME) is never replaced.
TEST_F(io_AtomicOutputs, RefusesADirectoryWithFilesOfItsOwn) {
  const fs::path out = dir_ / "home";
  fs::create_directories(out);
  std::ofstream(out / "thesis.tex") << "mine\n";
  AtomicOutputs files(out.string());
  files.Add("summary.json", "{}\n");
  try {
    files.Commit();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "-o");
    EXPECT_NE(std::string(e.what()).find("not a scole-sim result directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckOutputDir(out.string()), InputError);
  EXPECT_EQ(Listing(out), (std::set<std::string>{"thesis.tex"}));
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"home"}));
  // A result directory with a file added by hand is refused too (the file would be lost).
  Commit(dir_ / "r", {{"summary.json", "{}\n"}});
  std::ofstream(dir_ / "r" / "notes.txt") << "mine\n";
  EXPECT_THROW(Commit(dir_ / "r", {{"summary.json", "{}\n"}}), InputError);
  EXPECT_EQ(ReadFile(dir_ / "r" / "notes.txt"), "mine\n");
}

TEST_F(io_AtomicOutputs, DuplicateNamesAreRefusedBeforeDirIsTouched) {
  const fs::path out = dir_ / "out";
  Commit(out, {{"summary.json", "old\n"}});
  AtomicOutputs files(out.string());
  files.Add("summary.json", "new\n");
  files.Add("matrices-t1.0000-M.mtx", "a\n");
  files.Add("matrices-t1.0000-M.mtx", "b\n");
  try {
    files.Commit();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output");
  }
  EXPECT_EQ(ReadFile(out / "summary.json"), "old\n");
  EXPECT_TRUE(VerifiedManifest(out.string(), true));
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"out"}));
}

TEST_F(io_AtomicOutputs, UnwritableDirectoryIsAnInputErrorAndWritesNothing) {
  std::ofstream(dir_ / "plain-file") << "x\n";
  AtomicOutputs files((dir_ / "plain-file" / "out").string());
  files.Add("summary.json", "{}\n");
  EXPECT_THROW(files.Commit(), InputError);
  EXPECT_THROW(CheckOutputDir((dir_ / "plain-file").string()), InputError);  // a file, not a directory
  EXPECT_THROW(CheckOutputDir(""), InputError);
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"plain-file"}));
  EXPECT_EQ(ReadFile(dir_ / "plain-file"), "x\n");
}

// Staging directories of a dead process of this host are removed; those of a live process
// and anything that is a symlink (planted) are not, and a symlink is never followed.
TEST_F(io_AtomicOutputs, StaleStagingIsRemovedAndSymlinksAreNotFollowed) {
  const std::string prefix = ".out.staging-" + HostTag() + "-";
  const fs::path dead = dir_ / (prefix + std::to_string(DeadPid()) + "-00000000deadbeef");
  const fs::path live = dir_ / (prefix + std::to_string(::getppid()) + "-0000000000000001");
  const fs::path planted = dir_ / (prefix + std::to_string(DeadPid()) + "-0000000000000002");
  fs::create_directories(dead);
  std::ofstream(dead / "summary.json") << "half\n";
  fs::create_directories(live);
  fs::create_directories(dir_ / "elsewhere");
  std::ofstream(dir_ / "elsewhere" / "precious.txt") << "keep\n";
  fs::create_directory_symlink(dir_ / "elsewhere", planted);
  CheckOutputDir((dir_ / "out").string());
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::is_symlink(planted));
  Commit(dir_ / "out", {{"summary.json", "{}\n"}});
  EXPECT_EQ(Listing(dir_ / "elsewhere"), (std::set<std::string>{"precious.txt"}));
  EXPECT_EQ(ReadFile(dir_ / "elsewhere" / "precious.txt"), "keep\n");
  EXPECT_EQ(Listing(dir_ / "out"), (std::set<std::string>{"summary.json", "manifest.json"}));
}

TEST_F(io_AtomicOutputs, VerificationFindsEveryKindOfDamage) {
  const fs::path out = dir_ / "out";
  Commit(out, {{"summary.json", "{\"a\": 1}\n"}, {"history.csv", "t\n0\n"}});
  EXPECT_TRUE(VerifiedManifest(out.string(), true));
  std::ofstream(out / "summary.json") << "{\"a\": 2}\n";  // the same size, other bytes
  EXPECT_TRUE(VerifiedManifest(out.string(), false));
  std::string why;
  EXPECT_FALSE(VerifiedManifest(out.string(), true, &why));
  EXPECT_NE(why.find("summary.json"), std::string::npos) << why;
  fs::remove(out / "history.csv");
  EXPECT_FALSE(VerifiedManifest(out.string(), false, &why));
  EXPECT_NE(why.find("history.csv"), std::string::npos) << why;
  // A damaged result directory is still ours: the next run replaces it.
  Commit(out, {{"summary.json", "{}\n"}});
  EXPECT_TRUE(VerifiedManifest(out.string(), true));
  std::ofstream(out / "manifest.json") << "garbage";
  EXPECT_FALSE(VerifiedManifest(out.string(), false));
}

// A failure keeps the earlier result beside error.json, listed under `earlier`; the next
// success replaces both.
TEST_F(io_AtomicOutputs, AFailureKeepsTheEarlierResultBesideErrorJson) {
  const fs::path out = dir_ / "out";
  Commit(out, {{"summary.json", "{}\n"}, {"history.csv", "t\n"}});
  for (int attempt = 0; attempt < 2; ++attempt) {  // a failure after a failure keeps it too
    AtomicOutputs failure(out.string());
    failure.SetStatus("input_error");
    failure.Add("error.json", "{\"status\": \"input_error\"}\n");
    failure.KeepEarlierResult();
    failure.Commit();
    EXPECT_EQ(Listing(out), (std::set<std::string>{"summary.json", "history.csv", "error.json", "manifest.json"}));
    const auto m = VerifiedManifest(out.string(), true);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->Find("status")->Text(), "input_error");
    EXPECT_EQ(m->Find("earlier.inputs.sha256")->Text(), "ab12");
    EXPECT_EQ(ReadFile(out / "summary.json"), "{}\n");
  }
  Commit(out, {{"summary.json", "{}\n"}});
  EXPECT_EQ(Listing(out), (std::set<std::string>{"summary.json", "manifest.json"}));
}

TEST_F(io_AtomicOutputs, WriteFileAtomicallyReplacesWholeAndLeavesNoTemporary) {
  const fs::path table = dir_ / "sweep.csv";
  WriteFileAtomically(table.string(), "a,b\n1,2\n");
  WriteFileAtomically(table.string(), "c\n");
  EXPECT_EQ(ReadFile(table), "c\n");
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"sweep.csv"}));
}

}  // namespace
}  // namespace scole::io
