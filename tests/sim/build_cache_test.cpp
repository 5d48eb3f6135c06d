// BuildCache (include/scole/sim/build_cache.hpp): an entry is built once per key and type,
// the least recently used goes first, a failed build stores nothing; shared by threads, an
// entry is built once however many ask for it at the same time, and different keys are built
// concurrently.
#include "scole/sim/build_cache.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

using scole::sim::BuildCache;

TEST(sim_BuildCache, BuildsOncePerKeyAndType) {
  BuildCache cache;
  int builds = 0;
  auto make = [&] { return std::make_shared<const int>(++builds); };
  EXPECT_EQ(1, *cache.Get<int>("a", make));
  EXPECT_EQ(1, *cache.Get<int>("a", make));
  EXPECT_EQ(2, *cache.Get<int>("b", make));
  // The same key under another type is another entry.
  EXPECT_EQ(7.5, *cache.Get<double>("a", [] { return std::make_shared<const double>(7.5); }));
  EXPECT_EQ(1, *cache.Get<int>("a", make));
  EXPECT_EQ(2, builds);
  EXPECT_EQ(2, cache.hits());
  EXPECT_EQ(3, cache.misses());
}

TEST(sim_BuildCache, EvictsTheLeastRecentlyUsed) {
  BuildCache cache(2);
  int builds = 0;
  auto make = [&] { return std::make_shared<const int>(++builds); };
  cache.Get<int>("a", make);
  cache.Get<int>("b", make);
  cache.Get<int>("a", make);  // a is now the most recent
  cache.Get<int>("c", make);  // evicts b
  EXPECT_EQ(3, builds);
  cache.Get<int>("a", make);
  EXPECT_EQ(3, builds);
  cache.Get<int>("b", make);  // built again
  EXPECT_EQ(4, builds);
}

TEST(sim_BuildCache, AFailedBuildStoresNothing) {
  BuildCache cache;
  EXPECT_THROW(cache.Get<int>("a", []() -> std::shared_ptr<const int> { throw std::runtime_error("bad model"); }),
               std::runtime_error);
  EXPECT_EQ(3, *cache.Get<int>("a", [] { return std::make_shared<const int>(3); }));
}

TEST(sim_BuildCache, EntriesOutliveEviction) {
  BuildCache cache(1);
  const auto held = cache.Get<int>("a", [] { return std::make_shared<const int>(5); });
  cache.Get<int>("b", [] { return std::make_shared<const int>(6); });  // evicts a
  EXPECT_EQ(5, *held);  // still owned by its user
}

TEST(sim_BuildCache, ManyThreadsAskingForOneKeyBuildItOnce) {
  BuildCache cache;
  std::atomic<int> built{0};
  auto slow = [&] {  // long enough that every thread asks while it is being built
    ++built;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return std::make_shared<const int>(42);
  };
  constexpr int kThreads = 8;
  std::vector<std::shared_ptr<const int>> got(kThreads);
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k) threads.emplace_back([&, k] { got[k] = cache.Get<int>("model", slow); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(1, built.load());
  for (const auto& p : got) EXPECT_EQ(got[0], p) << "one object, shared";
  EXPECT_EQ(1, cache.misses());
  EXPECT_EQ(kThreads - 1, cache.hits());
  ASSERT_EQ(1u, cache.builds().size());
  EXPECT_EQ(1, cache.builds().begin()->second);
}

TEST(sim_BuildCache, AThreadWaitingForAFailedBuildBuildsItself) {
  BuildCache cache;
  std::mutex m;
  std::condition_variable cv;
  bool first_started = false;
  std::atomic<int> attempts{0};
  std::thread first([&] {
    EXPECT_THROW(cache.Get<int>("a",
                                [&]() -> std::shared_ptr<const int> {
                                  ++attempts;
                                  {
                                    const std::lock_guard<std::mutex> g(m);
                                    first_started = true;
                                  }
                                  cv.notify_all();
                                  std::this_thread::sleep_for(std::chrono::milliseconds(100));
                                  throw std::runtime_error("bad model");
                                }),
                 std::runtime_error);
  });
  {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return first_started; });
  }
  // Asks while the first build runs: waits, sees it fail, builds the entry itself.
  const auto v = cache.Get<int>("a", [&] {
    ++attempts;
    return std::make_shared<const int>(3);
  });
  first.join();
  EXPECT_EQ(3, *v);
  EXPECT_EQ(2, attempts.load());
  EXPECT_EQ(3, *cache.Get<int>("a", [] { return std::make_shared<const int>(4); }));  // stored now
}

TEST(sim_BuildCache, DifferentKeysBuildConcurrently) {
  BuildCache cache;
  std::mutex m;
  std::condition_variable cv;
  int started = 0;
  // Each build waits (at most 10 s) until both have started: with one build at a time under
  // the cache's lock they could not both be running.
  auto build = [&](int v) {
    return [&, v] {
      std::unique_lock<std::mutex> lock(m);
      ++started;
      cv.notify_all();
      cv.wait_for(lock, std::chrono::seconds(10), [&] { return started == 2; });
      return std::make_shared<const int>(started == 2 ? v : -1);
    };
  };
  int a = 0, b = 0;
  std::thread ta([&] { a = *cache.Get<int>("a", build(1)); });
  std::thread tb([&] { b = *cache.Get<int>("b", build(2)); });
  ta.join();
  tb.join();
  EXPECT_EQ(1, a);
  EXPECT_EQ(2, b);
}

TEST(sim_BuildCache, ABuildAskingForItsOwnKeyIsABug) {
  BuildCache cache;
  EXPECT_THROW(cache.Get<int>("a", [&] { return cache.Get<int>("a", [] { return std::make_shared<const int>(1); }); }),
               std::logic_error);
  EXPECT_EQ(2, *cache.Get<int>("a", [] { return std::make_shared<const int>(2); }));  // nothing stored
}

}  // namespace
