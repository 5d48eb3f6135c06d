// BuildCache (include/scole/sim/build_cache.hpp): an entry is built once per key and type,
// the least recently used goes first, a failed build stores nothing.
#include "scole/sim/build_cache.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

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

}  // namespace
