// SPDX-License-Identifier: MIT
// ChunkedVector: growth never moves an element (references stay valid), indexing across
// chunk boundaries, clear keeps the chunks, and the byte count.
#include <sabpi/tree/chunked_vector.hpp>

#include <doctest/doctest.h>

#include <cstddef>
#include <memory>
#include <string>

TEST_SUITE("tree") {
  TEST_CASE("ChunkedVector: elements never move, chunks of 2^bits") {
    sabpi::ChunkedVector<std::size_t, 4> v;  // chunks of 16
    CHECK(v.empty());
    CHECK(v.capacity() == 0);
    v.push_back(0);
    const std::size_t* first = &v[0];
    for (std::size_t i = 1; i < 100; ++i) v.push_back(i * i);
    CHECK(&v[0] == first);  // a std::vector would have moved it about 7 times by now
    CHECK(v.size() == 100);
    CHECK(v.capacity() == 112);  // 7 chunks of 16
    for (std::size_t i = 0; i < 100; ++i) CHECK(v[i] == i * i);
    CHECK(v.back() == 99 * 99);
    CHECK(v.memory_bytes() >= 112 * sizeof(std::size_t));
    v.clear();
    CHECK(v.size() == 0);
    CHECK(v.capacity() == 112);
    v.reserve(200);
    CHECK(v.capacity() == 208);  // 13 chunks
  }

  TEST_CASE("ChunkedVector: non-trivial elements are built and destroyed once") {
    const auto counter = std::make_shared<int>(0);
    {
      sabpi::ChunkedVector<std::shared_ptr<int>, 2> v;
      for (int i = 0; i < 10; ++i) v.push_back(counter);
      CHECK(counter.use_count() == 11);
      sabpi::ChunkedVector<std::shared_ptr<int>, 2> copy = v;
      CHECK(counter.use_count() == 21);
      copy.clear();
      CHECK(counter.use_count() == 11);
      sabpi::ChunkedVector<std::shared_ptr<int>, 2> moved = std::move(v);
      CHECK(moved.size() == 10);
      CHECK(counter.use_count() == 11);
    }
    CHECK(counter.use_count() == 1);
    sabpi::ChunkedVector<std::string, 1> words;
    words.emplace_back(3, 'x');
    words.emplace_back("abc");
    words.emplace_back("long enough to allocate on the heap, surely");
    CHECK(words[0] == "xxx");
    CHECK(words[2].size() == 43);
  }
}
