// SPDX-License-Identifier: MIT
// `sabpi ltlf`: an LTLf formula's minimal DFA, as a transition table or a Graphviz drawing.

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sabpi/ltlf/ltlf.hpp>

#include "command_registry.hpp"

namespace {

// The atoms of a cube as a conjunction ("true" if it fixes none).
std::string cube_label(const sabpi::LetterCube& cube, const std::vector<std::string>& atoms) {
  std::string s;
  for (std::size_t k = 0; k < atoms.size(); ++k) {
    const sabpi::Letter bit = sabpi::Letter{1} << k;
    if ((cube.care & bit) == 0) continue;
    if (!s.empty()) s += " & ";
    if ((cube.value & bit) == 0) s += '!';
    s += atoms[k];
  }
  return s.empty() ? "true" : s;
}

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

void write_dot(const sabpi::ExplicitDfa& dfa, const std::string& formula, std::ostream& out) {
  std::string escaped;
  for (char c : formula) {
    if (c == '"' || c == '\\') escaped += '\\';
    escaped += c;
  }
  out << "digraph dfa {\n  rankdir=LR;\n  label=\"" << escaped << "\";\n"
      << "  node [shape=circle];\n  start [shape=point];\n  start -> " << dfa.initial() << ";\n";
  for (sabpi::AutomatonState q = 0; q < dfa.num_states(); ++q) {
    if (dfa.is_accepting(q)) out << "  " << q << " [shape=doublecircle];\n";
    if (dfa.is_trap(q)) out << "  " << q << " [style=filled, fillcolor=gray80];\n";
  }
  for (sabpi::AutomatonState q = 0; q < dfa.num_states(); ++q) {
    for (const sabpi::Guard& g : dfa.guards(q)) {
      std::string label;
      for (const sabpi::LetterCube& c : g.cubes) {
        if (!label.empty()) label += " | ";
        const std::string term = cube_label(c, dfa.atoms());
        label +=
            g.cubes.size() > 1 && term.find('&') != std::string::npos ? "(" + term + ")" : term;
      }
      out << "  " << q << " -> " << g.target << " [label=\"" << label << "\"];\n";
    }
  }
  out << "}\n";
}

}  // namespace

SABPI_REGISTER_COMMAND(ltlf, [](CLI::App& parent) -> sabpi::cli::Run {
  auto* cmd = parent.add_subcommand(
      "ltlf",
      "Translate an LTLf formula to its minimal DFA (on non-empty traces) and print it. "
      "Letters are bitmasks over the atoms in order of first appearance.");
  struct Options {
    std::string formula;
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
  cmd->add_option("formula", opt->formula, "the LTLf formula (quote it)")->required();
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
    const auto syntax =
        opt->syntax == "spot" ? sabpi::ltlf::Syntax::spot : sabpi::ltlf::Syntax::standard;
    sabpi::ltlf::Formula formula;
    try {
      formula = sabpi::ltlf::parse(opt->formula, syntax);
    } catch (const sabpi::ltlf::ParseError& e) {
      throw sabpi::cli::UsageError(e.what());
    }
    if (opt->format == "table" && sabpi::ltlf::atoms(formula).size() > 24) {
      throw sabpi::cli::UsageError(
          "the table lists 2^|aps| letters per state: use --format dot beyond 24 atoms");
    }
    std::optional<sabpi::ExplicitDfa> translated;
    try {
      translated.emplace(sabpi::ltlf::to_dfa(formula, {.max_states = opt->max_states}));
    } catch (const std::invalid_argument& e) {
      throw sabpi::cli::UsageError(e.what());  // e.g. more than 32 atoms
    } catch (const std::length_error&) {
      std::cerr << "sabpi ltlf: more than " << opt->max_states
                << " states explored before minimisation; raise --max-states to go on\n";
      return sabpi::cli::exit_failure;
    }
    const sabpi::ExplicitDfa& dfa = *translated;
    if (opt->format == "dot") {
      write_dot(dfa, opt->formula, std::cout);
    } else {
      write_table(dfa, std::cout);
    }
    std::cout.flush();
    return std::cout ? sabpi::cli::exit_success : sabpi::cli::exit_failure;
  };
});
