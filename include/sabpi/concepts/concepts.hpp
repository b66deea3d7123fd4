#pragma once
/// \file
/// The compile-time contracts between sabpi's components. A solver is a composition of
/// models of these concepts (DESIGN §3); a wrong type fails here, with the concept's name.

#include <concepts>
#include <cstddef>
#include <cstdint>

namespace sabpi {

/// A letter of the task's alphabet: bit k is set iff the k-th atom of the automaton holds.
using Letter = std::uint32_t;
/// A state of a deterministic automaton, dense in [0, num_states()).
using AutomatonState = std::uint32_t;

/// \brief A complete deterministic finite automaton over letters (bitmasks of atoms).
///
/// Must provide: `initial()`, `next(q, letter)` (total: defined for every state and
/// letter), `is_accepting(q)`, `is_trap(q)` (no accepting state reachable) and
/// `num_states()`, all callable on a const object.
/// The compiler cannot check: that `next` is O(1) amortised (it sits on the propagation
/// hot path), that `is_trap` really means "no accepting state is reachable", and that
/// calls on one object from several threads are safe if the type says so.
/// Satisfied by: `ExplicitDfa` (from an LTLf formula), user-written automata.
template <class A>
concept Automaton = requires(const A& a, AutomatonState q, Letter letter) {
  { a.initial() } -> std::convertible_to<AutomatonState>;
  { a.next(q, letter) } -> std::convertible_to<AutomatonState>;
  { a.is_accepting(q) } -> std::convertible_to<bool>;
  { a.is_trap(q) } -> std::convertible_to<bool>;
  { a.num_states() } -> std::convertible_to<std::size_t>;
};

/// \brief A robot's continuous dynamics, already discretised by an integrator.
///
/// Must provide: the types `State` and `Control` (fixed-size Eigen vectors), `step(x, u, dt)`
/// (one integration step of xdot = f(x, u)), `is_valid(x)` (bounds, hard obstacles,
/// velocity limits), `distance(a, b)` (the metric for nearest neighbours), and
/// `control_lower()` / `control_upper()` (the box U).
/// The compiler cannot check: that `step` is deterministic (the evaluator re-integrates the
/// policy's controls and must land on the same states), that `distance` is a metric.
/// Satisfied by: `Integrated<Model, Rk4>` for the library's models, user robots.
template <class D>
concept Dynamics = requires(const D& d, const typename D::State& x, const typename D::Control& u,
                            double dt) {
  typename D::State;
  typename D::Control;
  { d.step(x, u, dt) } -> std::same_as<typename D::State>;
  { d.is_valid(x) } -> std::convertible_to<bool>;
  { d.distance(x, x) } -> std::convertible_to<double>;
  { d.control_lower() } -> std::convertible_to<typename D::Control>;
  { d.control_upper() } -> std::convertible_to<typename D::Control>;
};

/// \brief Dynamics whose metric a spatial index can prune with.
///
/// Must provide: `box_distance_bound(q, lo, hi)`, a lower bound on `distance(q, p)` over every
/// state `p` with `lo <= p <= hi` coordinate-wise (the cell of a k-d tree). It is 0 for
/// coordinates the metric ignores, and must account for wrap-around (angles).
/// The compiler cannot check: that it is a true lower bound (a violated bound makes the
/// nearest-neighbour search return a node that is not the nearest).
/// Satisfied by: every library model; `SpatialIndex` falls back to a scan without it.
template <class D>
concept IndexableDynamics = Dynamics<D> && requires(const D& d, const typename D::State& x) {
  { d.box_distance_bound(x, x, x) } -> std::convertible_to<double>;
};

}  // namespace sabpi
