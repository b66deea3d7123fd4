#pragma once
/// \file
/// EST-style node selection (Hsu, Latombe and Motwani, "Path planning in expansive
/// configuration spaces", 1997): expand nodes in sparsely covered parts of the space.

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/random/rng.hpp"

namespace sabpi {

/// \brief Picks a uniformly random occupied grid cell, then a uniformly random node in it,
/// so a node's chance falls with the number of nodes sharing its cell.
///
/// A cell is a discrete mode (belief) and a square of `cell_size` over the first two state
/// coordinates (the workspace position of the library's models).
template <Dynamics D>
class EstExpander {
 public:
  using State = typename D::State;

  explicit EstExpander(const D&, double cell_size = 0.5) : inverse_cell_(1.0 / cell_size) {}

  void clear() {
    cell_of_key_.clear();
    for (auto& c : cells_) c.clear();
    used_ = 0;
    size_ = 0;
  }

  void add(std::uint32_t id, const State& x, std::uint32_t mode) {
    const auto cx = static_cast<std::int64_t>(std::floor(x[0] * inverse_cell_));
    const auto cy = static_cast<std::int64_t>(std::floor(x[1] * inverse_cell_));
    const std::uint64_t key = (static_cast<std::uint64_t>(mode) << 40) ^
                              (static_cast<std::uint64_t>(cx & 0xFFFFF) << 20) ^
                              static_cast<std::uint64_t>(cy & 0xFFFFF);
    auto [it, fresh] = cell_of_key_.try_emplace(key, static_cast<std::uint32_t>(used_));
    if (fresh) {
      if (used_ == cells_.size()) cells_.emplace_back();
      ++used_;
    }
    cells_[it->second].push_back(id);
    ++size_;
  }

  std::size_t size() const { return size_; }

  template <class S>
  std::uint32_t select(Rng& rng, S&) {
    const auto& cell = cells_[rng.below(used_)];
    return cell[rng.below(cell.size())];
  }

 private:
  double inverse_cell_;
  std::unordered_map<std::uint64_t, std::uint32_t> cell_of_key_;
  std::vector<std::vector<std::uint32_t>> cells_;  ///< reused across clear()
  std::size_t used_ = 0;
  std::size_t size_ = 0;
};

}  // namespace sabpi
