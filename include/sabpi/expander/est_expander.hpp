// SPDX-License-Identifier: MIT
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

/// \brief Per discrete mode (as in `RrtExpander`), a grid of cells of `cell_size` over the
/// first two state coordinates (the workspace position of the library's models): `select`
/// picks an active mode, then one of its occupied cells, then a node of that cell, all
/// uniformly, so a node's chance falls with the number of nodes sharing its cell.
template <Dynamics D>
class EstExpander {
 public:
  using State = typename D::State;

  explicit EstExpander(const D&, double cell_size = 0.5) : inverse_cell_(1.0 / cell_size) {}

  void reset() {
    modes_.clear();
    slot_of_mode_.clear();
    active_.clear();
    size_ = 0;
  }

  void clear() {
    for (std::uint32_t s : active_) modes_[s].active = false;
    active_.clear();
    size_ = 0;
  }

  void activate(std::uint32_t mode) {
    const std::uint32_t s = slot(mode);
    if (modes_[s].active) return;
    modes_[s].active = true;
    active_.push_back(s);
    size_ += modes_[s].count;
  }

  void add(std::uint32_t id, const State& x, std::uint32_t mode) {
    Mode& m = modes_[slot(mode)];
    const auto cx = static_cast<std::int64_t>(std::floor(x[0] * inverse_cell_));
    const auto cy = static_cast<std::int64_t>(std::floor(x[1] * inverse_cell_));
    const std::uint64_t key =
        (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint32_t>(cy);
    auto [it, fresh] = m.cell_of_key.try_emplace(key, static_cast<std::uint32_t>(m.cells.size()));
    if (fresh) m.cells.emplace_back();
    m.cells[it->second].push_back(id);
    ++m.count;
    if (m.active) ++size_;
  }

  /// The EST selector weighs coverage only: subtree membership does not change it.
  void add_local(std::uint32_t, const State&, std::uint32_t) {}
  bool last_was_local() const { return false; }

  std::size_t size() const { return size_; }

  /// Bytes held by the cells (about: the hash maps' nodes are estimated).
  std::size_t memory_bytes() const {
    std::size_t bytes = modes_.capacity() * sizeof(Mode);
    for (const Mode& m : modes_) {
      bytes += m.cells.capacity() * sizeof(m.cells[0]) + m.cell_of_key.size() * 32;
      for (const auto& cell : m.cells) bytes += cell.capacity() * sizeof(std::uint32_t);
    }
    return bytes;
  }

  template <class S>
  std::uint32_t select(Rng& rng, S& sampler) {
    return pick(rng, sampler).id;
  }

  /// What `select` does: safe on several threads at once while no node is added or activated.
  template <class S>
  ExpanderPick pick(Rng& rng, S&) const {
    std::uint32_t s;
    do {
      s = active_[active_.size() > 1 ? rng.below(active_.size()) : 0];
    } while (modes_[s].count == 0);
    const Mode& m = modes_[s];
    const auto& cell = m.cells[rng.below(m.cells.size())];
    return {cell[rng.below(cell.size())], false};
  }

 private:
  struct Mode {
    std::unordered_map<std::uint64_t, std::uint32_t> cell_of_key;
    std::vector<std::vector<std::uint32_t>> cells;
    std::size_t count = 0;
    bool active = false;
  };

  std::uint32_t slot(std::uint32_t mode) {
    auto [it, fresh] = slot_of_mode_.try_emplace(mode, static_cast<std::uint32_t>(modes_.size()));
    if (fresh) modes_.emplace_back();
    return it->second;
  }

  double inverse_cell_;
  std::vector<Mode> modes_;
  std::unordered_map<std::uint32_t, std::uint32_t> slot_of_mode_;
  std::vector<std::uint32_t> active_;
  std::size_t size_ = 0;
};

}  // namespace sabpi
