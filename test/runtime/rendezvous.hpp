#pragma once
// In-process all-to-all exchange for tests: every participant deposits its value for round k and
// blocks until all participants have, then everyone gets all values of round k.

#include <condition_variable>
#include <map>
#include <mutex>

namespace dtpp::test {

template <typename Key, typename Value>
class Rendezvous {
 public:
  explicit Rendezvous(size_t participants) : n_(participants) {}
  std::map<Key, Value> exchange(int round, const Key& me, const Value& v) {
    std::unique_lock<std::mutex> lock(mutex_);
    auto& slot = rounds_[round];
    slot[me] = v;
    if (slot.size() == n_) cv_.notify_all();
    cv_.wait(lock, [&] { return rounds_[round].size() == n_; });
    return rounds_[round];
  }

 private:
  size_t n_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<int, std::map<Key, Value>> rounds_;
};

}  // namespace dtpp::test
