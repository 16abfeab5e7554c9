// A fixed-capacity FIFO for the filter's sample buffers: storage is allocated
// once in the constructor; push on a full buffer drops the oldest element and
// says so, so a caller can count the loss. Single-threaded.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace navd {

template <typename T>
class RingBuffer {
 public:
  explicit RingBuffer(std::size_t capacity) : data_(capacity) {
    if (capacity == 0) throw std::invalid_argument("RingBuffer capacity must be positive");
  }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return data_.size(); }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == data_.size(); }
  const T& front() const { return data_[head_]; }
  const T& back() const { return (*this)[size_ - 1]; }
  /// i-th element from the front.
  const T& operator[](std::size_t i) const { return data_[(head_ + i) % data_.size()]; }
  /// Appends; returns false when the oldest element had to be dropped.
  bool push(const T& v) {
    bool kept = true;
    if (size_ == data_.size()) {
      pop();
      kept = false;
    }
    data_[(head_ + size_) % data_.size()] = v;
    ++size_;
    return kept;
  }
  void pop() {
    head_ = (head_ + 1) % data_.size();
    --size_;
  }
  void clear() { head_ = size_ = 0; }

 private:
  std::vector<T> data_;
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace navd
