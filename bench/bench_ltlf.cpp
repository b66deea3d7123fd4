// SPDX-License-Identifier: MIT
// LTLf front end: translation time and minimal DFA size per pattern family as n grows, and the
// throughput of ExplicitDfa::next on the planner's hot path (dense table and lazy cache).

#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <sabpi/ltlf/ltlf.hpp>
#include <sabpi/ltlf/patterns.hpp>

namespace {

namespace pat = sabpi::ltlf::patterns;

void translate(benchmark::State& state, const std::string& text) {
  const sabpi::ltlf::Formula formula = sabpi::ltlf::parse(text);
  std::size_t states = 0;
  std::size_t nodes = 0;
  for (auto _ : state) {
    const sabpi::ExplicitDfa dfa = sabpi::ltlf::to_dfa(formula);
    states = dfa.num_states();
    nodes = dfa.num_diagram_nodes();
    benchmark::DoNotOptimize(states);
  }
  state.counters["states"] = static_cast<double>(states);
  state.counters["diagram_nodes"] = static_cast<double>(nodes);
  state.counters["atoms"] = static_cast<double>(sabpi::ltlf::atoms(formula).size());
}

void BM_translate_sequence(benchmark::State& state) {
  translate(state, pat::sequence(static_cast<std::size_t>(state.range(0))));
}
BENCHMARK(BM_translate_sequence)->DenseRange(1, 20)->Unit(benchmark::kMillisecond);

void BM_translate_eventually_conjunction(benchmark::State& state) {
  translate(state, pat::eventually_conjunction(static_cast<std::size_t>(state.range(0))));
}
BENCHMARK(BM_translate_eventually_conjunction)->DenseRange(1, 16)->Unit(benchmark::kMillisecond);

void BM_translate_response_conjunction(benchmark::State& state) {
  translate(state, pat::response_conjunction(static_cast<std::size_t>(state.range(0))));
}
BENCHMARK(BM_translate_response_conjunction)->DenseRange(1, 12)->Unit(benchmark::kMillisecond);

void BM_translate_until_chain(benchmark::State& state) {
  translate(state, pat::binary_chain(static_cast<std::size_t>(state.range(0)), "U"));
}
BENCHMARK(BM_translate_until_chain)->DenseRange(2, 20, 2)->Unit(benchmark::kMillisecond);

void BM_translate_release_chain(benchmark::State& state) {
  translate(state, pat::binary_chain(static_cast<std::size_t>(state.range(0)), "R"));
}
BENCHMARK(BM_translate_release_chain)->DenseRange(2, 20, 2)->Unit(benchmark::kMillisecond);

void BM_translate_weak_until_chain(benchmark::State& state) {
  translate(state, pat::binary_chain(static_cast<std::size_t>(state.range(0)), "W"));
}
BENCHMARK(BM_translate_weak_until_chain)->DenseRange(2, 20, 2)->Unit(benchmark::kMillisecond);

void BM_translate_next_chain(benchmark::State& state) {
  translate(state, pat::next_chain(static_cast<std::size_t>(state.range(0))));
}
BENCHMARK(BM_translate_next_chain)->DenseRange(2, 20, 2)->Unit(benchmark::kMillisecond);

void BM_translate_benchmark_tasks(benchmark::State& state) {
  static const char* tasks[] = {"(!door U correctkey) & F door", "!obs U exit",
                                "G fuel & (!sample U (sample & good))",
                                "G !obs & ((!a & !b) U ((a & fire) | (b & !fire)))"};
  translate(state, tasks[state.range(0)]);
}
BENCHMARK(BM_translate_benchmark_tasks)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// next() as the planner calls it: a few distinct letters (its regions' labels), random states.
void next_throughput(benchmark::State& state, const std::string& text) {
  const sabpi::ExplicitDfa dfa = sabpi::ExplicitDfa::from_ltlf(text);
  std::mt19937_64 rng(1);
  std::vector<sabpi::Letter> letters(8);
  for (auto& l : letters) l = static_cast<sabpi::Letter>(rng());
  std::vector<std::pair<sabpi::AutomatonState, sabpi::Letter>> queries(4096);
  for (auto& [q, l] : queries) {
    q = static_cast<sabpi::AutomatonState>(rng() % dfa.num_states());
    l = letters[rng() % letters.size()];
  }
  std::size_t i = 0;
  sabpi::AutomatonState sink = 0;
  for (auto _ : state) {
    const auto& [q, l] = queries[i++ & 4095];
    sink += dfa.next(q, l);
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["states"] = static_cast<double>(dfa.num_states());
  state.counters["dense"] = dfa.has_dense_table() ? 1 : 0;
}

void BM_next_dense_fire(benchmark::State& state) {
  next_throughput(state, "G !obs & ((!a & !b) U ((a & fire) | (b & !fire)))");
}
BENCHMARK(BM_next_dense_fire);

void BM_next_lazy_sequence20(benchmark::State& state) {
  next_throughput(state, pat::sequence(20));
}
BENCHMARK(BM_next_lazy_sequence20);

void BM_next_lazy_response10(benchmark::State& state) {
  next_throughput(state, pat::response_conjunction(10));
}
BENCHMARK(BM_next_lazy_response10);

}  // namespace
