#include "scole/sim/build_cache.hpp"

#include <condition_variable>
#include <list>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace scole::sim {

struct BuildCache::Impl {
  int capacity;
  mutable std::mutex mutex;      // guards everything below
  std::condition_variable done;  // a build finished (stored or failed)
  std::list<std::pair<std::string, std::shared_ptr<const void>>> entries;  // most recent first
  std::map<std::string, std::thread::id> building;                         // key -> the builder
  std::map<std::string, long> builds;                                      // by type name
  long hits = 0, misses = 0;

  // The stored entry under `key` (made the most recent), or null.
  std::shared_ptr<const void> Lookup(const std::string& key) {
    for (auto it = entries.begin(); it != entries.end(); ++it)
      if (it->first == key) {
        entries.splice(entries.begin(), entries, it);
        return entries.front().second;
      }
    return nullptr;
  }
};

BuildCache::BuildCache(int capacity) : impl_(std::make_unique<Impl>()) { impl_->capacity = capacity; }
BuildCache::~BuildCache() = default;

std::shared_ptr<const void> BuildCache::FindOrBuild(const std::type_info& type, const std::string& key,
                                                    const std::function<std::shared_ptr<const void>()>& build) {
  Impl& c = *impl_;
  const std::string k = std::string(type.name()) + '\n' + key;
  std::unique_lock<std::mutex> lock(c.mutex);
  for (;;) {
    if (auto found = c.Lookup(k)) {
      ++c.hits;
      return found;
    }
    const auto b = c.building.find(k);
    if (b == c.building.end()) break;
    if (b->second == std::this_thread::get_id())
      throw std::logic_error("BuildCache: the build of an entry asks for the entry itself");
    c.done.wait(lock);  // another thread builds it: its entry, or our turn if it fails
  }
  ++c.misses;
  ++c.builds[type.name()];
  c.building.emplace(k, std::this_thread::get_id());
  lock.unlock();
  std::shared_ptr<const void> made;
  try {
    made = build();
  } catch (...) {
    lock.lock();
    c.building.erase(k);
    c.done.notify_all();
    throw;
  }
  lock.lock();
  c.building.erase(k);
  c.entries.emplace_front(k, made);
  while (static_cast<int>(c.entries.size()) > c.capacity) c.entries.pop_back();
  c.done.notify_all();
  return made;
}

long BuildCache::hits() const {
  const std::lock_guard<std::mutex> g(impl_->mutex);
  return impl_->hits;
}

long BuildCache::misses() const {
  const std::lock_guard<std::mutex> g(impl_->mutex);
  return impl_->misses;
}

std::map<std::string, long> BuildCache::builds() const {
  const std::lock_guard<std::mutex> g(impl_->mutex);
  return impl_->builds;
}

}  // namespace scole::sim
