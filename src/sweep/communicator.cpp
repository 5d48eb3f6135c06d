// The processes of a sweep: one, or MPI's world (built with SCOLE_HAVE_MPI and started by
// mpiexec). Over MPI the cases are scheduled dynamically (Schedule): rank 0's main thread hands
// out case positions, one message pair per case; rank 0 gathers the results and writes the
// table.
#include "scole/sweep/communicator.hpp"

#include <cstdlib>

#ifdef SCOLE_HAVE_MPI
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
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
  std::unique_ptr<CaseSource> Schedule(int, const std::atomic<int>*) override { return nullptr; }
  [[noreturn]] void Abort(int code) override { std::exit(code); }
};

#ifdef SCOLE_HAVE_MPI
// The schedule's messages: a worker rank sends kRequest or kGoodbye (it wants no more) with
// tag kAsk; rank 0 answers a request with a case position or -1 (none left) with tag kAnswer.
constexpr int kAsk = 101, kAnswer = 102, kRequest = 0, kGoodbye = 1;

// Rank 0: its workers take positions from the counter; its main thread answers the others.
class Dispatcher final : public CaseSource {
 public:
  Dispatcher(int cases, int ranks, const std::atomic<int>* stop) : cases_(cases), ranks_(ranks), stop_(stop) {}
  int Next() override {
    if (stop_ && stop_->load() != 0) return -1;
    const int i = next_++;
    return i < cases_ ? i : -1;
  }
  void Serve(const std::function<bool()>& workers_done) override {
    int goodbyes = 0;
    while (goodbyes < ranks_ - 1 || !workers_done()) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kAsk, MPI_COMM_WORLD, &flag, &st);
      if (!flag) {  // nothing to answer: look again in 0.5 ms (no busy core; the other ranks
                    // ask one case ahead, so the wait is hidden behind a running case)
        std::this_thread::sleep_for(std::chrono::microseconds(500));
        continue;
      }
      int msg = 0;
      MPI_Recv(&msg, 1, MPI_INT, st.MPI_SOURCE, kAsk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (msg == kGoodbye) {
        ++goodbyes;
        continue;
      }
      int i = Next();
      MPI_Send(&i, 1, MPI_INT, st.MPI_SOURCE, kAnswer, MPI_COMM_WORLD);
    }
  }
  int started() const { return std::min(next_.load(), cases_); }

 private:
  int cases_, ranks_;
  const std::atomic<int>* stop_;
  std::atomic<int> next_{0};
};

// Another rank: its main thread keeps one position ahead of the workers, asking rank 0.
class Requester final : public CaseSource {
 public:
  explicit Requester(const std::atomic<int>* stop) : stop_(stop) {}
  int Next() override {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return !queue_.empty() || exhausted_; });
    if (queue_.empty()) return -1;
    const int i = queue_.front();
    queue_.pop_front();
    cv_.notify_all();  // the main thread asks for the next one
    return i;
  }
  void Serve(const std::function<bool()>& workers_done) override {
    while (!workers_done()) {
      bool ask = false;
      {
        std::unique_lock<std::mutex> lock(m_);
        // Woken by a worker taking the queued case; the timeout only notices the end or a stop.
        cv_.wait_for(lock, std::chrono::milliseconds(5), [&] { return queue_.empty() && !exhausted_; });
        if (stop_ && stop_->load() != 0) exhausted_ = true;
        ask = queue_.empty() && !exhausted_;
      }
      if (ask) {
        int msg = kRequest, i = -1;
        MPI_Send(&msg, 1, MPI_INT, 0, kAsk, MPI_COMM_WORLD);
        MPI_Recv(&i, 1, MPI_INT, 0, kAnswer, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const std::lock_guard<std::mutex> lock(m_);
        if (i < 0) exhausted_ = true;
        else queue_.push_back(i);
      }
      cv_.notify_all();
    }
    int msg = kGoodbye;
    MPI_Send(&msg, 1, MPI_INT, 0, kAsk, MPI_COMM_WORLD);
  }

 private:
  const std::atomic<int>* stop_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<int> queue_;
  bool exhausted_ = false;
};

class MpiWorld final : public Communicator {
 public:
  MpiWorld(int* argc, char*** argv) {
    // Worker threads never call MPI; the main thread does (the schedule, the gather).
    int provided = MPI_THREAD_SINGLE;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    threads_ok_ = provided >= MPI_THREAD_FUNNELED;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  std::unique_ptr<CaseSource> Schedule(int cases, const std::atomic<int>* stop) override {
    if (size_ < 2 || !threads_ok_) return nullptr;
    if (rank_ != 0) return std::make_unique<Requester>(stop);
    auto d = std::make_unique<Dispatcher>(cases, size_, stop);
    dispatcher_ = d.get();
    return d;
  }
  int cases_started() const override { return dispatcher_ ? dispatcher_->started() : -1; }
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
  bool threads_ok_ = false;
  const Dispatcher* dispatcher_ = nullptr;  // owned by the sweep runner's caller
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
