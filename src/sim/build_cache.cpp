#include "scole/sim/build_cache.hpp"

#include <list>
#include <utility>

namespace scole::sim {

struct BuildCache::Impl {
  int capacity;
  std::list<std::pair<std::string, std::shared_ptr<const void>>> entries;  // most recent first
  long hits = 0, misses = 0;
};

BuildCache::BuildCache(int capacity) : impl_(std::make_unique<Impl>()) { impl_->capacity = capacity; }
BuildCache::~BuildCache() = default;

std::shared_ptr<const void> BuildCache::Find(const std::string& key) {
  auto& e = impl_->entries;
  for (auto it = e.begin(); it != e.end(); ++it)
    if (it->first == key) {
      e.splice(e.begin(), e, it);
      ++impl_->hits;
      return e.front().second;
    }
  ++impl_->misses;
  return nullptr;
}

void BuildCache::Store(const std::string& key, std::shared_ptr<const void> value) {
  auto& e = impl_->entries;
  e.emplace_front(key, std::move(value));
  while (static_cast<int>(e.size()) > impl_->capacity) e.pop_back();
}

long BuildCache::hits() const { return impl_->hits; }
long BuildCache::misses() const { return impl_->misses; }

}  // namespace scole::sim
