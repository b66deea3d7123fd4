// SPDX-License-Identifier: MIT
// Cost of one integration step, per model and integrator (items/s = steps/s).
//
// Each benchmark chains steps (x = step(x, u, dt)), so it measures latency, as propagation does.
// Controls keep every trajectory bounded for any iteration count: a circle for the cars, a
// constant drift for the integrators (a 1e-9 m/s^2 push for the double one), a hover
// with a small yaw torque for the quadcopter.

#include <sabpi/dynamics/dynamics.hpp>

#include <benchmark/benchmark.h>

namespace {

template <class D>
void run_steps(benchmark::State& state, const D& d, typename D::State x,
               const typename D::Control& u, double dt) {
  for (auto _ : state) {
    x = d.step(x, u, dt);
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class I>
void BM_single_integrator_2d(benchmark::State& state) {
  const sabpi::Integrated<sabpi::SingleIntegrator<2>, I> d;
  run_steps(state, d, Eigen::Vector2d{0.0, 0.0}, Eigen::Vector2d{1e-3, -1e-3}, 0.01);
}

template <class I>
void BM_double_integrator_2d(benchmark::State& state) {
  const sabpi::Integrated<sabpi::DoubleIntegrator<2>, I> d;
  // Accelerating at 1e-9 m/s^2 stays finite for any run length.
  run_steps(state, d, Eigen::Vector4d{0.0, 0.0, 0.1, -0.1}, Eigen::Vector2d{1e-9, 1e-9}, 0.01);
}

template <class I>
void BM_double_integrator_3d(benchmark::State& state) {
  const sabpi::Integrated<sabpi::DoubleIntegrator<3>, I> d;
  sabpi::DoubleIntegrator<3>::State x = sabpi::DoubleIntegrator<3>::State::Zero();
  run_steps(state, d, x, Eigen::Vector3d{1e-9, 1e-9, 1e-9}, 0.01);
}

template <class I>
void BM_second_order_car(benchmark::State& state) {
  const sabpi::Integrated<sabpi::SecondOrderCar, I> d;
  run_steps(state, d, Eigen::Vector4d{0.0, 0.0, 0.3, 0.8}, Eigen::Vector2d{0.0, 0.4}, 0.01);
}

template <class I>
void BM_fuel_car(benchmark::State& state) {
  // A bottomless tank, so that the fuel coordinate stays finite however long the run.
  const sabpi::Integrated<sabpi::FuelCar, I> d(
      sabpi::FuelCar({.idle_burn = 0.0, .speed_burn = 0.0}));
  sabpi::FuelCar::State x;
  x << 0.0, 0.0, 0.3, 0.8, 1.0;
  run_steps(state, d, x, Eigen::Vector2d{0.0, 0.4}, 0.01);
}

template <class I>
void BM_quadcopter(benchmark::State& state) {
  const sabpi::Integrated<sabpi::Quadcopter, I> d;
  sabpi::Quadcopter::State x = sabpi::Quadcopter::State::Zero();
  x[2] = 2.0;
  const auto& p = d.model().params();
  run_steps(state, d, x, Eigen::Vector4d{p.mass * p.gravity, 0.0, 0.0, 1e-9}, 0.01);
}

template <class Model>
void BM_distance(benchmark::State& state) {
  const Model m;
  typename Model::State a = 0.5 * (m.state_lower() + m.state_upper());
  typename Model::State b = 0.25 * m.state_lower() + 0.75 * m.state_upper();
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(m.distance(a, b));
  }
  state.SetItemsProcessed(state.iterations());
}

template <class Model>
void BM_box_distance_bound(benchmark::State& state) {
  const Model m;
  const typename Model::State lo = m.state_lower(), hi = 0.5 * (m.state_lower() + m.state_upper());
  typename Model::State q = 0.25 * m.state_lower() + 0.75 * m.state_upper();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(m.box_distance_bound(q, lo, hi));
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK_TEMPLATE(BM_single_integrator_2d, sabpi::Euler);
BENCHMARK_TEMPLATE(BM_single_integrator_2d, sabpi::Rk4);
BENCHMARK_TEMPLATE(BM_double_integrator_2d, sabpi::Euler);
BENCHMARK_TEMPLATE(BM_double_integrator_2d, sabpi::Rk4);
BENCHMARK_TEMPLATE(BM_double_integrator_3d, sabpi::Euler);
BENCHMARK_TEMPLATE(BM_double_integrator_3d, sabpi::Rk4);
BENCHMARK_TEMPLATE(BM_second_order_car, sabpi::Euler);
BENCHMARK_TEMPLATE(BM_second_order_car, sabpi::Rk4);
BENCHMARK_TEMPLATE(BM_fuel_car, sabpi::Euler);
BENCHMARK_TEMPLATE(BM_fuel_car, sabpi::Rk4);
BENCHMARK_TEMPLATE(BM_quadcopter, sabpi::Euler);
BENCHMARK_TEMPLATE(BM_quadcopter, sabpi::Rk4);
BENCHMARK_TEMPLATE(BM_distance, sabpi::SecondOrderCar);
BENCHMARK_TEMPLATE(BM_distance, sabpi::Quadcopter);
BENCHMARK_TEMPLATE(BM_box_distance_bound, sabpi::SecondOrderCar);
BENCHMARK_TEMPLATE(BM_box_distance_bound, sabpi::Quadcopter);
