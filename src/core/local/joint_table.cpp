#include "joint_table.hpp"

#include <algorithm>

namespace dtpp {
namespace detail {
namespace {
uint64_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return h;
}
}  // namespace

JointTable::JointTable(int width) : width_(width) {
  const size_t capacity = 1024;
  mask_ = capacity - 1;
  keys_.assign(capacity * width_, 0);
  values_.assign(capacity, 0.0);
  used_.assign(capacity, 0);
}

void JointTable::clear() {
  std::fill(used_.begin(), used_.end(), 0);
  count_ = 0;
}

size_t JointTable::slot(const int* key) const {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int k = 0; k < width_; ++k) h = mix(h ^ static_cast<uint32_t>(key[k]));
  size_t i = h & mask_;
  while (used_[i] && !std::equal(key, key + width_, &keys_[i * width_])) i = (i + 1) & mask_;
  return i;
}

void JointTable::grow() {
  std::vector<int> old_keys;
  std::vector<double> old_values;
  std::vector<uint8_t> old_used;
  old_keys.swap(keys_);
  old_values.swap(values_);
  old_used.swap(used_);
  const size_t capacity = (mask_ + 1) * 2;
  mask_ = capacity - 1;
  keys_.assign(capacity * width_, 0);
  values_.assign(capacity, 0.0);
  used_.assign(capacity, 0);
  for (size_t i = 0; i < old_used.size(); ++i) {
    if (!old_used[i]) continue;
    const size_t j = slot(&old_keys[i * width_]);
    used_[j] = 1;
    std::copy(&old_keys[i * width_], &old_keys[i * width_] + width_, &keys_[j * width_]);
    values_[j] = old_values[i];
  }
}

bool JointTable::improve(const int* key, double g) {
  size_t i = slot(key);
  if (used_[i]) {
    if (g <= values_[i]) return false;
    values_[i] = g;
    return true;
  }
  if (2 * (count_ + 1) > mask_ + 1) {
    grow();
    i = slot(key);
  }
  used_[i] = 1;
  std::copy(key, key + width_, &keys_[i * width_]);
  values_[i] = g;
  ++count_;
  return true;
}

}  // namespace detail
}  // namespace dtpp
