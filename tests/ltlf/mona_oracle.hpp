// SPDX-License-Identifier: MIT
#pragma once
// The MONA oracle of the LTLf tests: LTLf -> MONA's first-order logic over finite strings
// (M2L-Str, the encoding of LTLf2DFA), one `mona` run per formula (batched in one shell), its
// DFA read back as a dense table, and the checks the tests need on such tables: minimal size
// on non-empty traces and language equivalence with an `ExplicitDfa` on non-empty traces.
// `mona` is looked up on PATH.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <unistd.h>

#include <sabpi/ltlf/ltlf.hpp>

namespace sabpi_test {

/// A complete DFA as a dense table: next[q << num_atoms | letter].
struct TableDfa {
  std::size_t num_atoms = 0;
  std::uint32_t initial = 0;
  std::vector<std::uint8_t> accepting;
  std::vector<std::uint32_t> next;
  std::size_t num_states() const { return accepting.size(); }
  std::uint32_t step(std::uint32_t q, std::uint32_t letter) const {
    return next[(std::size_t{q} << num_atoms) | letter];
  }
};

/// The dense table of an ExplicitDfa (through next(), the hot-path member).
inline TableDfa to_table(const sabpi::ExplicitDfa& dfa) {
  TableDfa t;
  t.num_atoms = dfa.atoms().size();
  t.initial = dfa.initial();
  for (std::uint32_t q = 0; q < dfa.num_states(); ++q) {
    t.accepting.push_back(dfa.is_accepting(q) ? 1 : 0);
    for (std::uint32_t a = 0; a < (1u << t.num_atoms); ++a) t.next.push_back(dfa.next(q, a));
  }
  return t;
}

/// The number of states of the minimal DFA of t's language restricted to non-empty traces
/// (Moore refinement on the table, the empty trace a free choice: the smaller of the two).
inline std::size_t minimal_size_nonempty(const TableDfa& t) {
  const std::size_t n = t.num_states();
  const std::size_t letters = std::size_t{1} << t.num_atoms;
  std::size_t best = SIZE_MAX;
  for (int eps = 0; eps < 2; ++eps) {
    // The initial state is split off as a fresh state n with the chosen acceptance.
    std::vector<std::uint8_t> acc(t.accepting);
    acc.push_back(static_cast<std::uint8_t>(eps));
    auto succ = [&](std::size_t q, std::size_t a) -> std::size_t {
      return t.step(static_cast<std::uint32_t>(q == n ? t.initial : q),
                    static_cast<std::uint32_t>(a));
    };
    std::vector<std::uint32_t> cls(n + 1);
    for (std::size_t q = 0; q <= n; ++q) cls[q] = acc[q];
    std::size_t count = 0;
    while (true) {
      std::map<std::vector<std::uint32_t>, std::uint32_t> ids;
      std::vector<std::uint32_t> next(n + 1);
      for (std::size_t q = 0; q <= n; ++q) {
        std::vector<std::uint32_t> sig{cls[q]};
        for (std::size_t a = 0; a < letters; ++a) sig.push_back(cls[succ(q, a)]);
        next[q] = ids.try_emplace(sig, static_cast<std::uint32_t>(ids.size())).first->second;
      }
      cls = next;
      if (ids.size() == count) break;
      count = ids.size();
    }
    std::vector<char> seen(n + 1, 0);
    std::vector<std::size_t> stack{n};
    seen[n] = 1;
    std::vector<char> cls_seen(n + 1, 0);
    std::size_t reachable = 0;
    while (!stack.empty()) {
      const std::size_t q = stack.back();
      stack.pop_back();
      if (!cls_seen[cls[q]]) {
        cls_seen[cls[q]] = 1;
        ++reachable;
      }
      for (std::size_t a = 0; a < letters; ++a) {
        const std::size_t r = succ(q, a);
        if (!seen[r]) {
          seen[r] = 1;
          stack.push_back(r);
        }
      }
    }
    best = std::min(best, reachable);
  }
  return best;
}

/// Empty if a and b (same atoms, same bit order) accept the same non-empty traces; else a
/// shortest distinguishing trace, as letters.
inline std::vector<std::uint32_t> distinguishing_trace(const TableDfa& a, const TableDfa& b) {
  const std::size_t letters = std::size_t{1} << a.num_atoms;
  const std::pair<std::uint32_t, std::uint32_t> start{a.initial, b.initial};
  // Pairs are checked when reached by at least one letter (`start` only if re-reached).
  std::map<std::pair<std::uint32_t, std::uint32_t>, bool> visited;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> trace_of;
  trace_of[start] = {};
  std::size_t head = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> order{start};
  while (head < order.size()) {
    const auto p = order[head++];
    const std::vector<std::uint32_t> trace = trace_of[p];
    for (std::size_t l = 0; l < letters; ++l) {
      const std::pair<std::uint32_t, std::uint32_t> r{a.step(p.first, std::uint32_t(l)),
                                                      b.step(p.second, std::uint32_t(l))};
      if (visited[r]) continue;
      visited[r] = true;
      std::vector<std::uint32_t> t = trace;
      t.push_back(std::uint32_t(l));
      if (a.accepting[r.first] != b.accepting[r.second]) return t;
      trace_of[r] = t;
      order.push_back(r);
    }
  }
  return {};
}

// ---- LTLf -> M2L-Str -------------------------------------------------------------------------

class MonaEncoder {
 public:
  explicit MonaEncoder(std::vector<std::string> atoms) : atoms_(std::move(atoms)) {}

  std::string program(const sabpi::ltlf::Formula& f) {
    std::string out = "m2l-str;\n";
    if (!atoms_.empty()) {
      out += "var2 ";
      for (std::size_t i = 0; i < atoms_.size(); ++i) {
        out += (i ? ", " : "") + var(i);
      }
      out += ";\n";
    }
    out += encode(f, "0") + ";\n";
    return out;
  }

  std::string var(std::size_t i) const { return "P_" + atoms_[i]; }

 private:
  std::string fresh() { return "v" + std::to_string(counter_++); }

  std::string until(const sabpi::ltlf::Formula& a, const sabpi::ltlf::Formula& b,
                    const std::string& x) {
    const std::string y = fresh();
    const std::string z = fresh();
    return "(ex1 " + y + ": " + x + " <= " + y + " & " + encode(b, y) + " & (all1 " + z + ": (" +
           x + " <= " + z + " & " + z + " < " + y + ") => " + encode(a, z) + "))";
  }

  std::string encode(const sabpi::ltlf::Formula& f, const std::string& x) {
    using sabpi::ltlf::Op;
    const auto& o = f.operands();
    switch (f.op()) {
      case Op::constant_true:
        return "true";
      case Op::constant_false:
        return "false";
      case Op::atom: {
        const auto it = std::find(atoms_.begin(), atoms_.end(), f.name());
        return "(" + x + " in " + var(std::size_t(it - atoms_.begin())) + ")";
      }
      case Op::negation:
        return "~" + encode(o[0], x);
      case Op::conjunction:
      case Op::disjunction: {
        std::string s = "(";
        for (std::size_t i = 0; i < o.size(); ++i) {
          if (i) s += f.op() == Op::conjunction ? " & " : " | ";
          s += encode(o[i], x);
        }
        return s + ")";
      }
      case Op::implication:
        return "(" + encode(o[0], x) + " => " + encode(o[1], x) + ")";
      case Op::equivalence:
        return "(" + encode(o[0], x) + " <=> " + encode(o[1], x) + ")";
      case Op::strong_next: {
        const std::string y = fresh();
        return "(ex1 " + y + ": " + y + " = " + x + " + 1 & " + encode(o[0], y) + ")";
      }
      case Op::weak_next: {
        const std::string y = fresh();
        return "(all1 " + y + ": " + y + " = " + x + " + 1 => " + encode(o[0], y) + ")";
      }
      case Op::eventually: {
        const std::string y = fresh();
        return "(ex1 " + y + ": " + x + " <= " + y + " & " + encode(o[0], y) + ")";
      }
      case Op::always: {
        const std::string y = fresh();
        return "(all1 " + y + ": " + x + " <= " + y + " => " + encode(o[0], y) + ")";
      }
      case Op::until:
        return until(o[0], o[1], x);
      case Op::release:
        return "~" + until(sabpi::ltlf::Formula::make(Op::negation, {o[0]}),
                           sabpi::ltlf::Formula::make(Op::negation, {o[1]}), x);
      case Op::weak_until: {
        const std::string y = fresh();
        return "(" + until(o[0], o[1], x) + " | (all1 " + y + ": " + x + " <= " + y + " => " +
               encode(o[0], y) + "))";
      }
    }
    return "false";
  }

  std::vector<std::string> atoms_;
  std::size_t counter_ = 0;
};

/// Reads `mona -w` output into a table over `atoms` (bit k = atoms[k]). MONA's state 0 only
/// reads a dummy first symbol: the table starts at its successor.
inline TableDfa parse_mona(const std::string& text, const std::vector<std::string>& atoms) {
  MonaEncoder names(atoms);
  std::istringstream in(text);
  std::string line;
  std::vector<int> bit_of_column;
  std::vector<std::uint32_t> accepting;
  std::vector<std::uint32_t> dontcare;
  std::size_t n = 0;
  bool have_header = false;
  struct Edge {
    std::uint32_t from;
    std::string pattern;
    std::uint32_t to;
  };
  std::vector<Edge> edges;
  auto numbers = [](const std::string& s) {
    std::istringstream ss(s);
    std::vector<std::uint32_t> v;
    std::uint32_t x;
    while (ss >> x) v.push_back(x);
    return v;
  };
  while (std::getline(in, line)) {
    const std::string free = "DFA for formula with free variables:";
    if (line.rfind(free, 0) == 0) {
      have_header = true;
      std::istringstream ss(line.substr(free.size()));
      std::string name;
      while (ss >> name) {
        int bit = -1;
        for (std::size_t i = 0; i < atoms.size(); ++i) {
          if (names.var(i) == name) bit = int(i);
        }
        if (bit < 0) throw std::runtime_error("mona oracle: unexpected variable " + name);
        bit_of_column.push_back(bit);
      }
    } else if (line.rfind("Accepting states:", 0) == 0) {
      accepting = numbers(line.substr(17));
    } else if (line.rfind("Don't-care states:", 0) == 0) {
      dontcare = numbers(line.substr(18));
    } else if (line.rfind("Automaton has ", 0) == 0) {
      n = std::stoul(line.substr(14));
    } else if (line.rfind("State ", 0) == 0) {
      const auto colon = line.find(':');
      const auto arrow = line.find("-> state ");
      Edge e;
      e.from = std::uint32_t(std::stoul(line.substr(6, colon - 6)));
      e.pattern = line.substr(colon + 1, arrow - colon - 1);
      e.pattern.erase(std::remove(e.pattern.begin(), e.pattern.end(), ' '), e.pattern.end());
      e.to = std::uint32_t(std::stoul(line.substr(arrow + 9)));
      edges.push_back(e);
    }
  }
  if (!have_header || n < 2) throw std::runtime_error("mona oracle: cannot read:\n" + text);
  TableDfa t;
  t.num_atoms = atoms.size();
  const std::size_t letters = std::size_t{1} << atoms.size();
  t.next.assign(n * letters, UINT32_MAX);
  for (const Edge& e : edges) {
    if (e.pattern.size() != bit_of_column.size()) {
      throw std::runtime_error("mona oracle: bad transition pattern '" + e.pattern + "'");
    }
    for (std::size_t l = 0; l < letters; ++l) {
      bool match = true;
      for (std::size_t c = 0; c < e.pattern.size() && match; ++c) {
        const bool bit = (l >> bit_of_column[c]) & 1u;
        if (e.pattern[c] == '0' && bit) match = false;
        if (e.pattern[c] == '1' && !bit) match = false;
      }
      if (match) t.next[e.from * letters + l] = e.to;
    }
  }
  for (std::uint32_t v : t.next) {
    if (v == UINT32_MAX) throw std::runtime_error("mona oracle: incomplete DFA:\n" + text);
  }
  t.accepting.assign(n, 0);
  for (std::uint32_t q : accepting) t.accepting[q] = 1;
  t.initial = t.next[0];
  // Only MONA's dummy state 0 and its successor (the empty string) may be don't-care.
  for (std::uint32_t q : dontcare) {
    if (q != 0 && q != t.initial) {
      throw std::runtime_error("mona oracle: unexpected don't-care state " + std::to_string(q));
    }
  }
  return t;
}

/// Whether `mona` is on PATH.
inline bool mona_available() {
  return std::system("command -v mona > /dev/null 2>&1") == 0;
}

/// Runs MONA on every formula (one shell loop for the batch) and returns its DFAs, over each
/// formula's atoms in order of first appearance (the bit order of `ltlf::to_dfa`).
inline std::vector<TableDfa> mona_dfas(const std::vector<sabpi::ltlf::Formula>& formulas) {
  if (!mona_available()) {
    throw std::runtime_error(
        "mona is not on PATH: install it (scripts/install-deps.sh, Debian package 'mona'); the "
        "LTLf cross-check needs it");
  }
  static std::atomic<int> batch{0};
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() /
      ("sabpi_mona_" + std::to_string(::getpid()) + "_" + std::to_string(batch++) + "_" +
       std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(dir);
  std::vector<std::vector<std::string>> atoms;
  for (std::size_t i = 0; i < formulas.size(); ++i) {
    atoms.push_back(sabpi::ltlf::atoms(formulas[i]));
    MonaEncoder enc(atoms.back());
    std::ofstream(dir / ("f" + std::to_string(i) + ".mona")) << enc.program(formulas[i]);
  }
  const std::string cmd = "cd '" + dir.string() + "' && for i in $(seq 0 " +
                          std::to_string(formulas.size() - 1) +
                          "); do mona -w -q -n f$i.mona > f$i.out 2>&1 || exit 1; done";
  const int rc = formulas.empty() ? 0 : std::system(cmd.c_str());
  std::vector<TableDfa> out;
  std::string error;
  for (std::size_t i = 0; i < formulas.size() && error.empty(); ++i) {
    std::ifstream in(dir / ("f" + std::to_string(i) + ".out"));
    std::stringstream text;
    text << in.rdbuf();
    try {
      out.push_back(parse_mona(text.str(), atoms[i]));
    } catch (const std::exception& e) {
      error = std::string(e.what()) + "\nformula: " + formulas[i].to_string() +
              "\nmona exit status: " + std::to_string(rc);
    }
  }
  fs::remove_all(dir);
  if (!error.empty()) throw std::runtime_error(error);
  return out;
}

}  // namespace sabpi_test
