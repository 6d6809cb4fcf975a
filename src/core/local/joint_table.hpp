#pragma once
// Dominance table of the joint search: the best accumulated reward seen per joint node (a tuple
// of per-robot tree nodes, which also fixes the depth). Open addressing, grows at half load.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dtpp {
namespace detail {

class JointTable {
 public:
  explicit JointTable(int width);
  /// Stores g for `key` (width ints) and returns true if the key is new or g beats the stored
  /// value; returns false (node dominated) otherwise.
  bool improve(const int* key, double g);
  void clear();
  size_t size() const { return count_; }

 private:
  size_t slot(const int* key) const;
  void grow();

  int width_;
  size_t mask_ = 0, count_ = 0;
  std::vector<int> keys_;
  std::vector<double> values_;
  std::vector<uint8_t> used_;
};

}  // namespace detail
}  // namespace dtpp
