// SPDX-License-Identifier: MIT
// `sabpi ltlf`: an LTLf formula's minimal DFA, as a transition table or a Graphviz drawing.

#include <bit>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sabpi/ltlf/ltlf.hpp>

#include "command_registry.hpp"

namespace {

void write_table(const sabpi::ExplicitDfa& dfa, std::ostream& out) {
  std::string s = "aps:";
  for (const std::string& a : dfa.atoms()) s += ' ' + a;
  s += "\nstates: " + std::to_string(dfa.num_states());
  s += "\ninitial: " + std::to_string(dfa.initial());
  s += "\naccepting:";
  for (sabpi::AutomatonState q = 0; q < dfa.num_states(); ++q) {
    if (dfa.is_accepting(q)) s += ' ' + std::to_string(q);
  }
  s += "\ntrap:";
  for (sabpi::AutomatonState q = 0; q < dfa.num_states(); ++q) {
    if (dfa.is_trap(q)) s += ' ' + std::to_string(q);
  }
  s += '\n';
  out << s;
  const std::uint64_t letters = std::uint64_t{1} << dfa.atoms().size();
  for (sabpi::AutomatonState q = 0; q < dfa.num_states(); ++q) {
    s.clear();
    const std::string prefix = std::to_string(q) + ' ';
    for (std::uint64_t l = 0; l < letters; ++l) {
      s += prefix;
      s += std::to_string(l);
      s += ' ';
      s += std::to_string(dfa.next_uncached(q, static_cast<sabpi::Letter>(l)));
      s += '\n';
      if (s.size() > (1u << 16)) {
        out << s;
        s.clear();
      }
    }
    out << s;
  }
}

// A cube over up to 64 atoms: the bits it fixes and their values; labelled as a conjunction
// ("true" if it fixes none).
struct WideCube {
  std::uint64_t care = 0;
  std::uint64_t value = 0;
};

// Appends the cube's label to `out`; parenthesised when `paren` and it fixes two bits or more.
void append_cube_label(const WideCube& cube, const std::vector<std::string>& atoms, bool paren,
                       std::string& out) {
  if (cube.care == 0) {
    out += "true";
    return;
  }
  paren = paren && (cube.care & (cube.care - 1)) != 0;
  if (paren) out += '(';
  bool first = true;
  for (std::uint64_t rest = cube.care; rest != 0; rest &= rest - 1) {
    const int k = std::countr_zero(rest);
    if (!first) out += " & ";
    first = false;
    if ((cube.value >> k & 1u) == 0) out += '!';
    out += atoms[static_cast<std::size_t>(k)];
  }
  if (paren) out += ')';
}

// The Graphviz drawing from the translator's raw DFA (any number of atoms up to 64): edges
// grouped by target in order of first appearance, one cube per diagram path (low branch
// first), as ExplicitDfa::guards gives them.
void write_dot(const sabpi::detail::DfaData& dfa, const std::string& formula, std::ostream& out) {
  const std::size_t n = dfa.roots.size();
  // Successor sets first (each node visited once per state), for the traps: states from which
  // no accepting state is reachable. The edges are then written state by state, so memory
  // stays at one state's guards however many edges there are.
  std::vector<std::vector<std::uint32_t>> preds =
      sabpi::detail::dd_predecessors(dfa.table, dfa.roots);
  std::vector<std::uint8_t> trap(n, 1);
  std::vector<std::uint32_t> work;
  for (std::uint32_t q = 0; q < n; ++q) {
    if (dfa.accepting[q] != 0) {
      trap[q] = 0;
      work.push_back(q);
    }
  }
  while (!work.empty()) {
    const std::uint32_t q = work.back();
    work.pop_back();
    for (std::uint32_t p : preds[q]) {
      if (trap[p] != 0) {
        trap[p] = 0;
        work.push_back(p);
      }
    }
  }
  preds = {};
  std::string escaped;
  for (char c : formula) {
    if (c == '"' || c == '\\') escaped += '\\';
    escaped += c == '\n' || c == '\r' ? ' ' : c;
  }
  out << "digraph dfa {\n  rankdir=LR;\n  label=\"" << escaped << "\";\n"
      << "  node [shape=circle];\n  start [shape=point];\n  start -> " << dfa.initial << ";\n";
  for (std::uint32_t q = 0; q < n; ++q) {
    if (dfa.accepting[q] != 0) out << "  " << q << " [shape=doublecircle];\n";
    if (trap[q] != 0) out << "  " << q << " [style=filled, fillcolor=gray80];\n";
  }
  std::vector<std::pair<std::uint32_t, std::vector<WideCube>>> guards;
  std::vector<std::uint32_t> slot(n, 0);  // 1 + the index in guards of a target, this state
  std::vector<std::pair<sabpi::detail::DdRef, WideCube>> stack;
  std::string text;
  for (std::uint32_t q = 0; q < n; ++q) {
    guards.clear();
    stack.assign(1, {dfa.roots[q], WideCube{}});
    while (!stack.empty()) {
      const auto [r, cube] = stack.back();
      stack.pop_back();
      if (sabpi::detail::dd_is_leaf(r)) {
        const std::uint32_t t = sabpi::detail::dd_value(r);
        if (slot[t] == 0) {
          guards.emplace_back(t, std::vector<WideCube>{});
          slot[t] = static_cast<std::uint32_t>(guards.size());
        }
        guards[slot[t] - 1].second.push_back(cube);
        continue;
      }
      const sabpi::detail::DdNode& node = dfa.table.node(r);
      const std::uint64_t bit = std::uint64_t{1} << node.var;
      stack.push_back({node.hi, WideCube{cube.care | bit, cube.value | bit}});
      stack.push_back({node.lo, WideCube{cube.care | bit, cube.value}});
    }
    for (const auto& [target, cubes] : guards) {
      slot[target] = 0;
      text += "  ";
      text += std::to_string(q);
      text += " -> ";
      text += std::to_string(target);
      text += " [label=\"";
      for (std::size_t i = 0; i < cubes.size(); ++i) {
        if (i > 0) text += " | ";
        append_cube_label(cubes[i], dfa.atoms, cubes.size() > 1, text);
      }
      text += "\"];\n";
      if (text.size() > (1u << 16)) {
        out << text;
        text.clear();
      }
    }
  }
  out << text << "}\n";
}

// The whole of `path` ("-": standard input), or a UsageError naming it.
std::string read_formula_file(const std::string& path) {
  if (path == "-") {
    std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    if (std::cin.bad()) throw sabpi::cli::UsageError("cannot read the formula from standard input");
    return text;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sabpi::cli::UsageError("cannot open the formula file '" + path + "'");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw sabpi::cli::UsageError("cannot read the formula file '" + path + "'");
  return text;
}

}  // namespace

SABPI_REGISTER_COMMAND(ltlf, [](CLI::App& parent) -> sabpi::cli::Run {
  auto* cmd = parent.add_subcommand(
      "ltlf",
      "Translate an LTLf formula to its minimal DFA (on non-empty traces) and print it. "
      "Letters are bitmasks over the atoms in order of first appearance.");
  struct Options {
    std::string formula;
    std::string file;
    std::string method = "automatic";
    std::string format = "table";
    std::string syntax = "standard";
    // About 2 KB per explored state: 100k states stay well under a gigabyte (the library's own
    // default, 2 million, took 82 s and 3.8 GB on one formula).
    std::size_t max_states = 100'000;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--format", opt->format,
                  "table: one line 'q letter q2' per state and letter (after a header); "
                  "dot: Graphviz, edges labelled by formulas over the atoms")
      ->check(CLI::IsMember({"table", "dot"}))
      ->capture_default_str();
  cmd->add_option("--syntax", opt->syntax,
                  "standard: X strong next, WX weak next; spot: X weak next, X[!] strong next")
      ->check(CLI::IsMember({"standard", "spot"}))
      ->capture_default_str();
  cmd->add_option("--max-states", opt->max_states,
                  "give up (status 1) after exploring this many unminimised states")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--method", opt->method,
                  "automatic: progression on a small step budget, then (for !, &, |, ->, <-> "
                  "at the top) product, else the compositional translation, then progression "
                  "without a budget; progression; compositional; product: the connectives at "
                  "the top by products of their operands' DFAs (docs/ltlf.md)")
      ->check(CLI::IsMember({"automatic", "progression", "compositional", "product"}))
      ->capture_default_str();
  auto* file = cmd->add_option(
      "--file", opt->file,
      "read the formula from this file ('-': standard input), of any "
      "length; blanks and line breaks are spaces; required unless a formula is given");
  auto* text = cmd->add_option("formula", opt->formula,
                               "the LTLf formula (quote it); required unless --file is given");
  file->excludes(text);
  text->excludes(file);
  cmd->footer(
      "Operators, tightest first (docs/ltlf.md):\n"
      "  --syntax standard (the default):\n"
      "    prefix         !  X (strong next)  WX (weak next)  F (eventually)  G (always)\n"
      "    binary, right  U (until)  R (release)  W (weak until)\n"
      "    n-ary          & or && (and), then | or || (or)\n"
      "    right          -> (implies), then <-> (equivalence)\n"
      "    constants      true  false;  atoms [a-z_][a-z0-9_]*;  ( ) group\n"
      "  --syntax spot (Spot's ltlf2dfa, the LTLf synthesis datasets): the same, except\n"
      "    X is weak next, X[!] strong next (WX is an error), and 1, 0 are constants too");
  return [opt] {
    if (opt->file.empty() && opt->formula.empty()) {
      throw sabpi::cli::UsageError("give a formula, or --file FILE ('-' for standard input)");
    }
    const std::string source = opt->file.empty() ? opt->formula : read_formula_file(opt->file);
    const auto syntax =
        opt->syntax == "spot" ? sabpi::ltlf::Syntax::spot : sabpi::ltlf::Syntax::standard;
    sabpi::ltlf::Formula formula;
    try {
      formula = sabpi::ltlf::parse(source, syntax);
    } catch (const sabpi::ltlf::ParseError& e) {
      std::string what = e.what();
      // A long formula's caret line is unreadable: keep the reason and the column only.
      if (source.size() > 200) what = what.substr(0, what.find('\n'));
      throw sabpi::cli::UsageError(what);
    }
    const std::size_t num_atoms = sabpi::ltlf::atoms(formula).size();
    if (opt->format == "table" && num_atoms > 24) {
      throw sabpi::cli::UsageError(
          "the table lists 2^|aps| letters per state: use --format dot beyond 24 atoms");
    }
    const auto method = opt->method == "progression" ? sabpi::ltlf::TranslationMethod::progression
                        : opt->method == "compositional"
                            ? sabpi::ltlf::TranslationMethod::compositional
                        : opt->method == "product" ? sabpi::ltlf::TranslationMethod::product
                                                   : sabpi::ltlf::TranslationMethod::automatic;
    std::optional<sabpi::detail::DfaData> translated;
    try {
      translated.emplace(
          sabpi::ltlf::to_dfa_data(formula, {.max_states = opt->max_states, .method = method}));
    } catch (const std::invalid_argument& e) {
      throw sabpi::cli::UsageError(e.what());  // more than 64 atoms
    } catch (const std::length_error&) {
      std::cerr << "sabpi ltlf: more than " << opt->max_states
                << " states explored before minimisation; raise --max-states to go on\n";
      return sabpi::cli::exit_failure;
    }
    if (opt->format == "dot") {
      write_dot(*translated, source, std::cout);
    } else {
      write_table(sabpi::ExplicitDfa(std::move(*translated)), std::cout);
    }
    std::cout.flush();
    return std::cout ? sabpi::cli::exit_success : sabpi::cli::exit_failure;
  };
});
