// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Regions of the robot's state space: boxes, balls, half-balls and half-spaces on chosen
/// state coordinates, their intersections and unions, and arbitrary predicates. All are
/// plain values evaluated without virtual calls: typed compositions (`a & b`, `a | b`, `!a`,
/// `predicate(f)`) are templates, and `Region` is the runtime union-of-intersections used
/// where a problem keeps a list of regions of one type.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "sabpi/core/validation.hpp"

namespace sabpi {

/// At most this many state coordinates per primitive (planar and spatial regions).
inline constexpr int max_region_axes = 3;

/// Tag base of sabpi's region types; it enables the `&`, `|` and `!` compositions.
struct RegionBase {};

/// \brief A set of states.
///
/// Must provide: `contains(x)` for the state type `S`.
/// The compiler cannot check: that `contains` is pure (the planner and the evaluator call it
/// on the same states and must agree).
/// Satisfied by: `Box`, `Ball`, `HalfBall`, `Halfspace`, `Region`, their compositions,
/// `Predicate<F>`.
template <class R, class S>
concept RegionOver = requires(const R& r, const S& x) {
  { r.contains(x) } -> std::convertible_to<bool>;
};

/// The state coordinates a primitive looks at, e.g. {0, 1} for (x, y).
struct Axes {
  std::array<int, max_region_axes> index{};
  int count = 0;

  int operator[](int i) const { return index[static_cast<std::size_t>(i)]; }
  int max_index() const {
    return count == 0 ? -1 : *std::max_element(index.begin(), index.begin() + count);
  }
};

namespace detail {

inline Axes make_axes(std::initializer_list<int> axes, const char* what) {
  require(axes.size() >= 1 && axes.size() <= static_cast<std::size_t>(max_region_axes),
          std::string(what) + ".axes", axes.size(), "needs 1 to 3 state coordinates");
  Axes out;
  for (int a : axes) {
    require(a >= 0, std::string(what) + ".axes", a, "a state coordinate is >= 0");
    out.index[static_cast<std::size_t>(out.count++)] = a;
  }
  return out;
}

inline std::array<double, max_region_axes> make_point(std::initializer_list<double> values,
                                                      const Axes& axes, const std::string& field) {
  require(values.size() == static_cast<std::size_t>(axes.count), field, values.size(),
          "needs one value per axis (" + std::to_string(axes.count) + ")");
  std::array<double, max_region_axes> out{};
  std::size_t i = 0;
  for (double v : values) {
    require(!std::isnan(v), field + "[" + std::to_string(i) + "]", v, "must not be NaN");
    out[i++] = v;
  }
  return out;
}

}  // namespace detail

/// Closed axis-aligned box lo <= x[axes] <= hi.
struct Box : RegionBase {
  Axes axes;
  std::array<double, max_region_axes> lo{}, hi{};

  template <class S>
  bool contains(const S& x) const {
    for (int i = 0; i < axes.count; ++i) {
      const double v = x[axes[i]];
      if (v < lo[static_cast<std::size_t>(i)] || v > hi[static_cast<std::size_t>(i)]) return false;
    }
    return true;
  }
};

/// Closed ball |x[axes] - center| <= radius.
struct Ball : RegionBase {
  Axes axes;
  std::array<double, max_region_axes> center{};
  double radius = 0;

  template <class S>
  bool contains(const S& x) const {
    double d2 = 0;
    for (int i = 0; i < axes.count; ++i) {
      const double d = x[axes[i]] - center[static_cast<std::size_t>(i)];
      d2 += d * d;
    }
    return d2 <= radius * radius;
  }
};

/// A ball cut by the plane through its centre normal to one of its axes; `upper` keeps the
/// side x[axes[cut]] >= centre (a dome over the ground for cut = the height axis).
struct HalfBall : RegionBase {
  Ball ball;
  int cut = 0;
  bool upper = true;

  template <class S>
  bool contains(const S& x) const {
    const double v = x[ball.axes[cut]], c = ball.center[static_cast<std::size_t>(cut)];
    return (upper ? v >= c : v <= c) && ball.contains(x);
  }
};

/// x[axis] >= value (or <= value when `above` is false), e.g. fuel >= 0.
struct Halfspace : RegionBase {
  int axis = 0;
  double value = 0;
  bool above = true;

  template <class S>
  bool contains(const S& x) const {
    return above ? x[axis] >= value : x[axis] <= value;
  }
};

/// Box lo <= x[axes] <= hi; throws ValidationError for lo >= hi (an empty interior) or NaN.
inline Box box(std::initializer_list<int> axes, std::initializer_list<double> lo,
               std::initializer_list<double> hi) {
  Box b;
  b.axes = detail::make_axes(axes, "box");
  b.lo = detail::make_point(lo, b.axes, "box.lo");
  b.hi = detail::make_point(hi, b.axes, "box.hi");
  for (int i = 0; i < b.axes.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    detail::require(b.lo[k] < b.hi[k], "box.hi[" + std::to_string(i) + "]", b.hi[k],
                    "the box is empty: hi must exceed lo = " + detail::to_text(b.lo[k]));
  }
  return b;
}

/// Ball of `radius` around `center` on `axes`; throws ValidationError for radius < 0.
inline Ball ball(std::initializer_list<int> axes, std::initializer_list<double> center,
                 double radius) {
  Ball b;
  b.axes = detail::make_axes(axes, "ball");
  b.center = detail::make_point(center, b.axes, "ball.center");
  detail::require(radius >= 0 && std::isfinite(radius), "ball.radius", radius,
                  "must be finite and >= 0");
  b.radius = radius;
  return b;
}

/// Half-ball: `ball(axes, center, radius)` on the side x[axes[cut]] >= centre (or <=).
inline HalfBall half_ball(std::initializer_list<int> axes, std::initializer_list<double> center,
                          double radius, int cut, bool upper = true) {
  HalfBall h;
  h.ball = ball(axes, center, radius);
  detail::require(cut >= 0 && cut < h.ball.axes.count, "half_ball.cut", cut,
                  "must index one of the ball's axes");
  h.cut = cut;
  h.upper = upper;
  return h;
}

/// Half-space x[axis] >= value (above) or x[axis] <= value.
inline Halfspace halfspace(int axis, double value, bool above = true) {
  detail::require(axis >= 0, "halfspace.axis", axis, "a state coordinate is >= 0");
  detail::require(!std::isnan(value), "halfspace.value", value, "must not be NaN");
  return Halfspace{{}, axis, value, above};
}

/// A primitive shape, the building block of `Region`.
using Primitive = std::variant<Box, Ball, HalfBall, Halfspace>;

/// \brief A runtime union of intersections of primitives: one type for lists of regions.
///
/// `contains(x)` holds iff x lies in every primitive of at least one clause.
struct Region : RegionBase {
  std::vector<std::vector<Primitive>> clauses;

  Region() = default;
  template <class P>
  requires std::constructible_from<Primitive, P> Region(P primitive)
      : clauses{{Primitive(std::move(primitive))}} {}  // NOLINT: implicit by design

  template <class S>
  bool contains(const S& x) const {
    for (const auto& clause : clauses) {
      bool inside = true;
      for (const auto& p : clause) {
        if (!std::visit([&](const auto& shape) { return shape.contains(x); }, p)) {
          inside = false;
          break;
        }
      }
      if (inside) return true;
    }
    return false;
  }

  /// The largest state coordinate any primitive reads (-1 when empty).
  int max_axis() const {
    int m = -1;
    for (const auto& clause : clauses)
      for (const auto& p : clause)
        m = std::max(m, std::visit(
                            [](const auto& s) {
                              using T = std::decay_t<decltype(s)>;
                              if constexpr (std::is_same_v<T, Halfspace>)
                                return s.axis;
                              else if constexpr (std::is_same_v<T, HalfBall>)
                                return s.ball.axes.max_index();
                              else
                                return s.axes.max_index();
                            },
                            p));
    return m;
  }
};

inline Region operator|(Region a, const Region& b) {
  a.clauses.insert(a.clauses.end(), b.clauses.begin(), b.clauses.end());
  return a;
}

inline Region operator&(const Region& a, const Region& b) {
  Region out;
  for (const auto& ca : a.clauses)
    for (const auto& cb : b.clauses) {
      auto clause = ca;
      clause.insert(clause.end(), cb.begin(), cb.end());
      out.clauses.push_back(std::move(clause));
    }
  return out;
}

/// Typed compositions for regions that `Region` cannot hold (complements, predicates).
template <class A, class B>
struct Intersection : RegionBase {
  A a;
  B b;
  template <class S>
  bool contains(const S& x) const {
    return a.contains(x) && b.contains(x);
  }
};

template <class A, class B>
struct Union : RegionBase {
  A a;
  B b;
  template <class S>
  bool contains(const S& x) const {
    return a.contains(x) || b.contains(x);
  }
};

template <class A>
struct Complement : RegionBase {
  A a;
  template <class S>
  bool contains(const S& x) const {
    return !a.contains(x);
  }
};

/// Any pure callable `bool(const State&)` as a region, e.g. `predicate([](auto& x) { return
/// x[4] > 0; })` for "fuel left".
template <class F>
struct Predicate : RegionBase {
  F f;
  template <class S>
  bool contains(const S& x) const {
    return static_cast<bool>(f(x));
  }
};

template <class F>
Predicate<F> predicate(F f) {
  return Predicate<F>{{}, std::move(f)};
}

template <class A, class B>
requires(std::derived_from<A, RegionBase>&& std::derived_from<B, RegionBase> &&
         !(std::convertible_to<A, Region> && std::convertible_to<B, Region>)) Intersection<A, B>
operator&(A a, B b) {
  return {{}, std::move(a), std::move(b)};
}

template <class A, class B>
requires(std::derived_from<A, RegionBase>&& std::derived_from<B, RegionBase> &&
         !(std::convertible_to<A, Region> && std::convertible_to<B, Region>)) Union<A, B>
operator|(A a, B b) {
  return {{}, std::move(a), std::move(b)};
}

template <class A>
requires std::derived_from<A, RegionBase> Complement<A>
operator!(A a) {
  return {{}, std::move(a)};
}

}  // namespace sabpi
