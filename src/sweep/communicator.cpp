// The processes of a sweep: one, or MPI's world (built with SCOLE_HAVE_MPI and started by
// mpiexec). Cases are dealt by the runner (DealCases: round-robin over a fixed shuffle); rank 0
// gathers the results and writes the table.
#include "scole/sweep/communicator.hpp"

#include <cstdlib>

#ifdef SCOLE_HAVE_MPI
#include <mpi.h>
#endif

namespace scole::sweep {

namespace {

class SingleProcess final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<std::string> GatherToRoot(const std::string& mine) override { return {mine}; }
  int Min(int mine) override { return mine; }
  int Max(int mine) override { return mine; }
  [[noreturn]] void Abort(int code) override { std::exit(code); }
};

#ifdef SCOLE_HAVE_MPI
class MpiWorld final : public Communicator {
 public:
  MpiWorld(int* argc, char*** argv) {
    MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiWorld() override { MPI_Finalize(); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::vector<std::string> GatherToRoot(const std::string& mine) override {
    int n = static_cast<int>(mine.size());
    std::vector<int> sizes(static_cast<std::size_t>(size_));
    MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(static_cast<std::size_t>(size_), 0);
    int total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += sizes[static_cast<std::size_t>(r)];
    }
    std::string all(static_cast<std::size_t>(rank_ == 0 ? total : 0), '\0');
    MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    if (rank_ != 0) return {};
    std::vector<std::string> out;
    for (int r = 0; r < size_; ++r)
      out.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                               static_cast<std::size_t>(sizes[static_cast<std::size_t>(r)])));
    return out;
  }

  int Min(int mine) override { return Reduce(mine, MPI_MIN); }
  int Max(int mine) override { return Reduce(mine, MPI_MAX); }
  [[noreturn]] void Abort(int code) override {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);  // MPI_Abort does not return; this tells the compiler so
  }

 private:
  static int Reduce(int mine, MPI_Op op) {
    int all = mine;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, op, MPI_COMM_WORLD);
    return all;
  }
  int rank_ = 0, size_ = 1;
};

/// Started by mpiexec (OpenMPI, or a PMI/PMIx launcher such as srun)?
bool LaunchedByMpiexec() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}
#endif

}  // namespace

std::unique_ptr<Communicator> Communicator::Create([[maybe_unused]] int* argc, [[maybe_unused]] char*** argv) {
#ifdef SCOLE_HAVE_MPI
  if (LaunchedByMpiexec()) return std::make_unique<MpiWorld>(argc, argv);
#endif
  return std::make_unique<SingleProcess>();
}

bool BuiltWithMpi() {
#ifdef SCOLE_HAVE_MPI
  return true;
#else
  return false;
#endif
}

}  // namespace scole::sweep
