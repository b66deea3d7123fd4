// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// What a picture needs from a dynamics: `Workspace<D>`, a traits class, and the concept
/// `DrawableDynamics`.
///
/// A picture draws the workspace: the state coordinates that are the robot's position, two of
/// them (one view) or three (a top view of the first two and a side view of the first and
/// third). `Workspace<D>::axes` names those coordinates; the trajectories, the regions (which
/// are boxes, balls and half-spaces over state coordinates) and the obstacles are all drawn on
/// them. `Workspace<D>::resources` names the state coordinates that are resources, such as
/// fuel: the pictures print their value at each stop and at each box of the policy tree.
///
/// Defaults: every dynamics with `workspace_position(x)` (all of sabpi's models) gets the
/// first 2 or 3 coordinates, as many as `workspace_position` returns; `FuelCar` adds its fuel;
/// `Integrated<M, I>` and `WithObstacles<D, F>` are drawn as what they wrap. A dynamics of
/// your own either has `workspace_position` on its first coordinates, or specialises
/// `Workspace`:
///
///     template <>
///     struct sabpi::viz::Workspace<MyBoat> {
///       static constexpr std::array<int, 2> axes = {1, 2};  // state (battery, x, y)
///       static constexpr std::array<std::string_view, 2> names = {"x [m]", "y [m]"};
///       static constexpr std::array<sabpi::viz::Resource, 1> resources = {{{0, "battery"}}};
///     };

#include <array>
#include <cstddef>
#include <string_view>
#include <type_traits>
#include <utility>

#include <sabpi/concepts/concepts.hpp>
#include <sabpi/dynamics/fuel_car.hpp>
#include <sabpi/dynamics/integrated.hpp>
#include <sabpi/dynamics/with_obstacles.hpp>

namespace sabpi::viz {

/// A quantity a state carries besides its position (fuel, a battery): shown as a number.
struct Resource {
  int coordinate = 0;     ///< the state coordinate that holds it
  std::string_view name;  ///< e.g. "fuel"
};

/// The workspace of a dynamics whose first `N` state coordinates are the position.
template <int N>
struct LeadingCoordinates {
  static_assert(N == 2 || N == 3, "a workspace is 2-D or 3-D");
  static constexpr std::array<int, N> axes = [] {
    std::array<int, N> a{};
    for (int i = 0; i < N; ++i) a[static_cast<std::size_t>(i)] = i;
    return a;
  }();
  static constexpr std::array<std::string_view, N> names = [] {
    std::array<std::string_view, N> n{};
    constexpr std::array<std::string_view, 3> xyz = {"x [m]", "y [m]", "z [m]"};
    for (std::size_t i = 0; i < N; ++i) n[i] = xyz[i];
    return n;
  }();
  static constexpr std::array<Resource, 0> resources = {};
};

/// \brief What a picture needs from the dynamics `D`: `axes` (2 or 3 state coordinates, the
/// workspace's x, y (, z)), `names` (one per axis, the axis titles; the text before the first
/// blank names the axis in view titles, e.g. "x [m]") and `resources` (an
/// array of `Resource`, possibly empty). The primary template is empty: `D` is not drawable
/// until it has `workspace_position` or a specialisation.
template <class D>
struct Workspace {};

/// Any dynamics with `workspace_position(x)`, a 2- or 3-vector of its leading coordinates.
template <class D>
requires requires(const D& d, const typename D::State& x) {
  {d.workspace_position(x)};
} &&(std::remove_cvref_t<decltype(std::declval<const D&>().workspace_position(
             std::declval<const typename D::State&>()))>::RowsAtCompileTime == 2 ||
     std::remove_cvref_t<decltype(std::declval<const D&>().workspace_position(
             std::declval<const typename D::State&>()))>::RowsAtCompileTime ==
         3) struct Workspace<D>
    : LeadingCoordinates<
          static_cast<int>(std::remove_cvref_t<decltype(std::declval<const D&>().workspace_position(
                               std::declval<const typename D::State&>()))>::RowsAtCompileTime)> {
};

/// `FuelCar`: (x, y, theta, v, fuel); the fuel is a resource.
template <>
struct Workspace<FuelCar> : LeadingCoordinates<2> {
  static constexpr std::array<Resource, 1> resources = {{{4, "fuel"}}};
};

/// A model integrated by `Integrated` is drawn as the model.
template <class M, class I>
struct Workspace<Integrated<M, I>> : Workspace<M> {};

/// Obstacles do not change the workspace; the pictures draw them from `free_space()`.
template <class D, class F>
struct Workspace<WithObstacles<D, F>> : Workspace<D> {};

/// \brief A dynamics the pictures can draw: `Workspace<D>` gives 2 or 3 axes within the state,
/// a name per axis and the resources.
/// Satisfied by: every sabpi dynamics, and any `Dynamics` with `workspace_position` or a
/// `Workspace` specialisation.
template <class D>
concept DrawableDynamics = Dynamics<D> && requires {
  Workspace<D>::axes;
  Workspace<D>::names;
  Workspace<D>::resources;
} &&(std::tuple_size_v<std::remove_cvref_t<decltype(Workspace<D>::axes)>> == 2 ||
     std::tuple_size_v<std::remove_cvref_t<decltype(Workspace<D>::axes)>> == 3) &&
    std::tuple_size_v<std::remove_cvref_t<decltype(Workspace<D>::names)>> ==
        std::tuple_size_v<std::remove_cvref_t<decltype(Workspace<D>::axes)>>&& std::is_same_v<
            typename std::remove_cvref_t<decltype(Workspace<D>::resources)>::value_type, Resource>;

/// The number of workspace axes of `D` (2 or 3).
template <DrawableDynamics D>
inline constexpr int workspace_dims_v =
    static_cast<int>(std::tuple_size_v<std::remove_cvref_t<decltype(Workspace<D>::axes)>>);

}  // namespace sabpi::viz
