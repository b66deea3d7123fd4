// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A growable array that never moves its elements: fixed-size chunks instead of one block
/// that doubles. A `std::vector` of a million tree nodes copies its whole content when it
/// doubles (0.4 s at 2^20 nodes of 150 bytes), which an anytime solver cannot afford inside
/// an iteration that must end by a deadline; here growing costs one chunk allocation.

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace sabpi {

/// \brief A sequence of `T` stored in chunks of 2^ChunkBits elements: `push_back` never moves
/// or copies existing elements (references stay valid), indexing is two loads.
///
/// Cleared chunks are kept for reuse, like a vector's capacity.
template <class T, unsigned ChunkBits = 12>
class ChunkedVector {
 public:
  static constexpr std::size_t chunk_size = std::size_t{1} << ChunkBits;

  ChunkedVector() = default;
  ChunkedVector(const ChunkedVector& other) {
    reserve(other.size_);
    for (std::size_t i = 0; i < other.size_; ++i) push_back(other[i]);
  }
  ChunkedVector(ChunkedVector&& other) noexcept
      : chunks_(std::move(other.chunks_)), size_(std::exchange(other.size_, 0)) {}
  ChunkedVector& operator=(ChunkedVector other) noexcept {
    swap(other);
    return *this;
  }
  ~ChunkedVector() { clear(); }

  void swap(ChunkedVector& other) noexcept {
    chunks_.swap(other.chunks_);
    std::swap(size_, other.size_);
  }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  /// Elements that fit without allocating.
  std::size_t capacity() const { return chunks_.size() * chunk_size; }

  T& operator[](std::size_t i) { return chunks_[i >> ChunkBits].get()[i & (chunk_size - 1)]; }
  const T& operator[](std::size_t i) const {
    return chunks_[i >> ChunkBits].get()[i & (chunk_size - 1)];
  }
  T& back() { return (*this)[size_ - 1]; }
  const T& back() const { return (*this)[size_ - 1]; }

  template <class... Args>
  T& emplace_back(Args&&... args) {
    if (size_ == capacity()) chunks_.emplace_back(allocate());
    T* slot = chunks_[size_ >> ChunkBits].get() + (size_ & (chunk_size - 1));
    ::new (static_cast<void*>(slot)) T(std::forward<Args>(args)...);
    ++size_;
    return *slot;
  }
  void push_back(const T& value) { emplace_back(value); }
  void push_back(T&& value) { emplace_back(std::move(value)); }

  /// Allocates the chunks for `n` elements now (so that growing to `n` allocates nothing).
  void reserve(std::size_t n) {
    const std::size_t chunks = (n + chunk_size - 1) >> ChunkBits;
    chunks_.reserve(chunks);
    while (chunks_.size() < chunks) chunks_.emplace_back(allocate());
  }

  /// Destroys every element; keeps the chunks.
  void clear() noexcept {
    for (std::size_t i = size_; i > 0; --i) (*this)[i - 1].~T();
    size_ = 0;
  }

  /// Bytes held: the chunks and the table of chunk pointers.
  std::size_t memory_bytes() const {
    return chunks_.size() * chunk_size * sizeof(T) + chunks_.capacity() * sizeof(void*);
  }

 private:
  struct Free {
    void operator()(T* p) const noexcept {
      ::operator delete (static_cast<void*>(p), std::align_val_t{alignof(T)});
    }
  };
  using Chunk = std::unique_ptr<T, Free>;

  static Chunk allocate() {
    return Chunk(
        static_cast<T*>(::operator new (chunk_size * sizeof(T), std::align_val_t{alignof(T)})));
  }

  std::vector<Chunk> chunks_;  // a pointer per chunk: 256 for 2^20 elements, never large
  std::size_t size_ = 0;
};

}  // namespace sabpi
