// The quadtree's node array: fixed-size chunks, so growing it never moves a
// node (references stay valid across splits) and never copies the array or
// touches fresh pages twice, as a doubling std::vector does (on
// ne50_afroeurasia, 447k nodes, the vector's regrowth and its page faults
// were a third of the build).
#ifndef NONOBTUSE_INTERNAL_QUADTREE_NODE_STORE_H
#define NONOBTUSE_INTERNAL_QUADTREE_NODE_STORE_H

#include <cstddef>
#include <memory>
#include <vector>

namespace nonobtuse {
namespace internal {

template <class T, int Shift = 12>
class Chunked_array {
 public:
  static constexpr std::size_t chunk = std::size_t(1) << Shift;

  Chunked_array() = default;
  Chunked_array(Chunked_array&&) noexcept = default;
  Chunked_array& operator=(Chunked_array&&) noexcept = default;
  Chunked_array(const Chunked_array& o) { *this = o; }
  Chunked_array& operator=(const Chunked_array& o) {
    if (this == &o) return *this;
    clear();
    grow_by(o.size_);
    for (std::size_t i = 0; i < size_; ++i) (*this)[i] = o[i];
    return *this;
  }

  T& operator[](std::size_t i) { return chunks_[i >> Shift][i & (chunk - 1)]; }
  const T& operator[](std::size_t i) const { return chunks_[i >> Shift][i & (chunk - 1)]; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return chunks_.size() * chunk; }

  /// Appends n default values.
  void grow_by(std::size_t n) {
    const std::size_t to = size_ + n;
    while (capacity() < to) chunks_.push_back(std::make_unique<T[]>(chunk));
    size_ = to;
  }
  /// Drops the elements from n on (reset to default values, so what they own is freed now).
  void shrink_to(std::size_t n) {
    for (std::size_t i = n; i < size_; ++i) (*this)[i] = T();
    size_ = n;
  }
  void clear() {
    chunks_.clear();
    size_ = 0;
  }

 private:
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace internal
}  // namespace nonobtuse

#endif
