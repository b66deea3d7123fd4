// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Problem files (docs/problem-files.md): YAML (or JSON, its subset) read into a
/// `sabpi::Scenario`. Every error names the file, the line and column (1-based) and the key
/// path, e.g. `fork.yaml:12:17: hidden.booleans[1].prior: must be in [0, 1], got 1.3`, and is
/// thrown as `ProblemFileError` (a `UsageError`: status 2). Unknown and duplicate keys are
/// errors; nothing is silently defaulted except what the reference documents.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <sabpi/automaton/atom_binding.hpp>
#include <sabpi/core/validation.hpp>
#include <sabpi/ltlf/ltlf.hpp>
#include <sabpi/ltlf/parser.hpp>
#include <sabpi/scenario/scenario.hpp>

#include "command_registry.hpp"

namespace sabpi::cli {

/// A malformed or invalid problem file (status 2).
class ProblemFileError : public UsageError {
 public:
  using UsageError::UsageError;
};

/// A problem file read into a scenario, with what the library's `Scenario` does not hold.
struct ProblemFile {
  std::string path;
  Scenario scenario;
  /// FNV-1a (64 bits) of the file's bytes, as 16 hex digits: names the exact problem a
  /// policy was made for.
  std::string content_hash;
};

/// FNV-1a, 64 bits, of `bytes`, as 16 lower-case hex digits.
inline std::string content_hash(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char out[17];
  for (int i = 15; i >= 0; --i) {
    out[i] = "0123456789abcdef"[h & 15U];
    h >>= 4;
  }
  out[16] = 0;
  return out;
}

namespace problem_file {

inline constexpr int max_nesting = 32;

inline std::string key_path(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}
inline std::string index_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

/// The reader of one document: checks shapes and values, and fails with file:line:col.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& path,
                         const std::string& what) const {
    std::string where = file_;
    if (at.IsDefined()) {
      const YAML::Mark m = at.Mark();
      if (m.line >= 0)
        where += ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
    }
    throw ProblemFileError(where + ": " + (path.empty() ? std::string("(top level)") : path) +
                           ": " + what);
  }

  /// `n` must be a map whose keys are all in `allowed` (each at most once) and include every
  /// key of `required`.
  void map(const YAML::Node& n, const std::string& path,
           std::initializer_list<std::string_view> required,
           std::initializer_list<std::string_view> optional = {}) const {
    if (!n.IsMap()) fail(n, path, "must be a map (key: value)");
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!it->first.IsScalar()) fail(it->first, path, "keys must be plain names");
      const std::string key = it->first.Scalar();
      const bool known = std::find(required.begin(), required.end(), key) != required.end() ||
                         std::find(optional.begin(), optional.end(), key) != optional.end();
      if (!known) {
        std::string list;
        for (auto k : required) list += (list.empty() ? "" : ", ") + std::string(k);
        for (auto k : optional) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(it->first, key_path(path, key), "unknown key (expected one of: " + list + ")");
      }
      if (!seen.insert(key).second) fail(it->first, key_path(path, key), "duplicate key");
    }
    for (auto k : required)
      if (!seen.count(std::string(k))) fail(n, key_path(path, k), "missing (required)");
  }

  /// The value of key `key` of map `n` (undefined when absent).
  static YAML::Node get(const YAML::Node& n, std::string_view key) {
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
    return YAML::Node(YAML::NodeType::Undefined);
  }

  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "must be a string");
    return n.Scalar();
  }

  /// A name: letters, digits and '_', not starting with a digit.
  std::string name(const YAML::Node& n, const std::string& path) const {
    std::string s = text(n, path);
    const bool ok = !s.empty() && !std::isdigit(static_cast<unsigned char>(s[0])) &&
                    std::all_of(s.begin(), s.end(), [](char c) {
                      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
                    });
    if (!ok)
      fail(n, path,
           "must be a name (letters, digits, '_' or '-', not starting with a digit), got '" + s +
               "'");
    return s;
  }

  double number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "must be a number");
    const std::string& s = n.Scalar();
    const char* begin = s.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (s.empty() || end != begin + s.size() || std::isspace(static_cast<unsigned char>(s[0])))
      fail(n, path, "must be a number, got '" + s + "'");
    if (!std::isfinite(v) || errno == ERANGE) fail(n, path, "must be a finite number, got " + s);
    return v;
  }

  double number_in(const YAML::Node& n, const std::string& path, double lo, double hi,
                   const char* range) const {
    const double v = number(n, path);
    if (v < lo || v > hi) fail(n, path, std::string("must be in ") + range + ", got " + n.Scalar());
    return v;
  }

  double positive(const YAML::Node& n, const std::string& path) const {
    const double v = number(n, path);
    if (!(v > 0)) fail(n, path, "must be > 0, got " + n.Scalar());
    return v;
  }

  std::uint64_t integer(const YAML::Node& n, const std::string& path, std::uint64_t lo,
                        std::uint64_t hi) const {
    if (!n.IsScalar()) fail(n, path, "must be an integer");
    const std::string& s = n.Scalar();
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size())
      fail(n, path, "must be an integer >= 0, got '" + s + "'");
    if (v < lo || v > hi)
      fail(n, path,
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + s);
    return v;
  }

  bool boolean(const YAML::Node& n, const std::string& path) const {
    if (n.IsScalar() && n.Scalar() == "true") return true;
    if (n.IsScalar() && n.Scalar() == "false") return false;
    fail(n, path, "must be true or false");
  }

  /// One of `choices`.
  std::string choice(const YAML::Node& n, const std::string& path,
                     std::initializer_list<std::string_view> choices) const {
    const std::string s = text(n, path);
    std::string list;
    for (auto c : choices) {
      if (s == c) return s;
      list += (list.empty() ? "" : ", ") + std::string(c);
    }
    fail(n, path, "must be one of " + list + ", got '" + s + "'");
  }

  void sequence(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence()) fail(n, path, "must be a list [ ... ]");
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& path,
                              std::size_t size = 0) const {
    sequence(n, path);
    if (size && n.size() != size)
      fail(n, path, "needs " + std::to_string(size) + " numbers, got " + std::to_string(n.size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], index_path(path, i)));
    return out;
  }

  std::vector<std::string> names(const YAML::Node& n, const std::string& path) const {
    sequence(n, path);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(name(n[i], index_path(path, i)));
    return out;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// The hidden environment's names, for conditions and sensors.
struct Hidden {
  bool booleans = true;            // independent booleans (else a joint prior over states)
  std::vector<std::string> names;  // variables (booleans) or environment states
  std::size_t size = 1;            // |E|
};

/// A region's shape: box, ball, half_ball, halfspace, or `all` / `any` of shapes.
inline Region shape(const Reader& r, const YAML::Node& n, const std::string& path, int depth = 0) {
  if (depth > max_nesting) r.fail(n, path, "nested too deeply");
  r.map(n, path, {}, {"box", "ball", "half_ball", "halfspace", "all", "any"});
  if (n.size() != 1)
    r.fail(n, path, "needs exactly one of box, ball, half_ball, halfspace, all, any");
  const std::string kind = n.begin()->first.Scalar();
  const YAML::Node v = n.begin()->second;
  const std::string p = key_path(path, kind);
  const auto axes_of = [&](const YAML::Node& parent) {
    const std::string ap = key_path(p, "axes");
    const YAML::Node a = Reader::get(parent, "axes");
    r.sequence(a, ap);
    if (a.size() < 1 || a.size() > static_cast<std::size_t>(max_region_axes))
      r.fail(a, ap, "needs 1 to 3 state coordinates, got " + std::to_string(a.size()));
    Axes out;
    for (std::size_t i = 0; i < a.size(); ++i)
      out.index[i] = static_cast<int>(r.integer(a[i], index_path(ap, i), 0, 63));
    out.count = static_cast<int>(a.size());
    return out;
  };
  const auto point = [&](const YAML::Node& parent, std::string_view key, const Axes& axes) {
    const std::string kp = key_path(p, key);
    const auto values =
        r.numbers(Reader::get(parent, key), kp, static_cast<std::size_t>(axes.count));
    std::array<double, max_region_axes> out{};
    std::copy(values.begin(), values.end(), out.begin());
    return out;
  };
  if (kind == "box") {
    r.map(v, p, {"axes", "lower", "upper"});
    Box b;
    b.axes = axes_of(v);
    b.lo = point(v, "lower", b.axes);
    b.hi = point(v, "upper", b.axes);
    for (int i = 0; i < b.axes.count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (!(b.lo[k] < b.hi[k]))
        r.fail(Reader::get(v, "upper")[k], index_path(key_path(p, "upper"), k),
               "must exceed lower (" + sabpi::detail::to_text(b.lo[k]) + "), got " +
                   sabpi::detail::to_text(b.hi[k]));
    }
    return b;
  }
  if (kind == "ball" || kind == "half_ball") {
    if (kind == "ball")
      r.map(v, p, {"axes", "center", "radius"});
    else
      r.map(v, p, {"axes", "center", "radius", "cut"}, {"side"});
    Ball b;
    b.axes = axes_of(v);
    b.center = point(v, "center", b.axes);
    const YAML::Node radius = Reader::get(v, "radius");
    b.radius = r.number(radius, key_path(p, "radius"));
    if (b.radius < 0) r.fail(radius, key_path(p, "radius"), "must be >= 0, got " + radius.Scalar());
    if (kind == "ball") return b;
    HalfBall h;
    h.ball = b;
    h.cut = static_cast<int>(r.integer(Reader::get(v, "cut"), key_path(p, "cut"), 0,
                                       static_cast<std::uint64_t>(b.axes.count - 1)));
    const YAML::Node side = Reader::get(v, "side");
    h.upper =
        !side.IsDefined() || r.choice(side, key_path(p, "side"), {"upper", "lower"}) == "upper";
    return h;
  }
  if (kind == "halfspace") {
    r.map(v, p, {"axis", "value"}, {"side"});
    Halfspace h;
    h.axis = static_cast<int>(r.integer(Reader::get(v, "axis"), key_path(p, "axis"), 0, 63));
    h.value = r.number(Reader::get(v, "value"), key_path(p, "value"));
    const YAML::Node side = Reader::get(v, "side");
    h.above =
        !side.IsDefined() || r.choice(side, key_path(p, "side"), {"above", "below"}) == "above";
    return h;
  }
  r.sequence(v, p);
  if (v.size() == 0) r.fail(v, p, "needs at least one shape");
  Region out = shape(r, v[0], index_path(p, 0), depth + 1);
  for (std::size_t i = 1; i < v.size(); ++i) {
    const Region next = shape(r, v[i], index_path(p, i), depth + 1);
    const std::size_t clauses = kind == "all" ? out.clauses.size() * next.clauses.size()
                                              : out.clauses.size() + next.clauses.size();
    if (clauses > 4096) r.fail(v, p, "expands to more than 4096 clauses (any of all)");
    out = kind == "all" ? (out & next) : (out | next);
  }
  return out;
}

/// A condition on the hidden state, as the set of environment states where it holds:
/// true, false, a variable (or environment state) name, {not: C}, {any: [C...]}, {all: [C...]}.
inline std::vector<bool> condition(const Reader& r, const YAML::Node& n, const std::string& path,
                                   const Hidden& h, int depth = 0) {
  if (depth > max_nesting) r.fail(n, path, "nested too deeply");
  if (n.IsScalar()) {
    const std::string s = n.Scalar();
    if (s == "true" || s == "false") return std::vector<bool>(h.size, s == "true");
    const auto it = std::find(h.names.begin(), h.names.end(), s);
    if (it == h.names.end())
      r.fail(n, path,
             "'" + s + "' is not a hidden " + (h.booleans ? "variable" : "environment state") +
                 " (declared under hidden." + (h.booleans ? "booleans" : "states") + ")");
    const auto k = static_cast<std::size_t>(it - h.names.begin());
    std::vector<bool> out(h.size);
    for (std::size_t e = 0; e < h.size; ++e) out[e] = h.booleans ? ((e >> k) & 1U) != 0 : e == k;
    return out;
  }
  r.map(n, path, {}, {"not", "any", "all"});
  if (n.size() != 1) r.fail(n, path, "needs exactly one of not, any, all");
  const std::string kind = n.begin()->first.Scalar();
  const YAML::Node v = n.begin()->second;
  const std::string p = key_path(path, kind);
  if (kind == "not") {
    auto out = condition(r, v, p, h, depth + 1);
    out.flip();
    return out;
  }
  r.sequence(v, p);
  std::vector<bool> out(h.size, kind == "all");
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto c = condition(r, v[i], index_path(p, i), h, depth + 1);
    for (std::size_t e = 0; e < h.size; ++e)
      out[e] = kind == "all" ? out[e] && c[e] : out[e] || c[e];
  }
  return out;
}

/// Reads a vector of model parameters: `key` of `robot` if present, else leaves `v` alone.
template <class V>
void vector_param(const Reader& r, const YAML::Node& robot, std::string_view key, V& v) {
  const YAML::Node n = Reader::get(robot, key);
  if (!n.IsDefined()) return;
  const auto values =
      r.numbers(n, key_path("robot", key), static_cast<std::size_t>(V::RowsAtCompileTime));
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = values[static_cast<std::size_t>(i)];
}
inline void scalar_param(const Reader& r, const YAML::Node& robot, std::string_view key, double& v,
                         bool must_be_positive = false) {
  const YAML::Node n = Reader::get(robot, key);
  if (!n.IsDefined()) return;
  v = must_be_positive ? r.positive(n, key_path("robot", key))
                       : r.number(n, key_path("robot", key));
}

template <class V>
void check_ordered(const Reader& r, const YAML::Node& robot, std::string_view upper_key,
                   const V& lo, const V& hi) {
  for (Eigen::Index i = 0; i < lo.size(); ++i)
    if (!(lo[i] <= hi[i])) {
      const YAML::Node n = Reader::get(robot, upper_key);
      r.fail(n.IsDefined() ? n : robot, key_path("robot", upper_key),
             "entry " + std::to_string(i) + " is below the lower bound " +
                 sabpi::detail::to_text(lo[i]));
    }
}

inline void car_params(const Reader& r, const YAML::Node& n, SecondOrderCarParams& car) {
  scalar_param(r, n, "speed_min", car.speed_min);
  scalar_param(r, n, "speed_max", car.speed_max);
  vector_param(r, n, "control_lower", car.control_lower);
  vector_param(r, n, "control_upper", car.control_upper);
  scalar_param(r, n, "position_weight", car.position_weight);
  scalar_param(r, n, "heading_weight", car.heading_weight);
  scalar_param(r, n, "speed_weight", car.speed_weight);
  check_ordered(r, n, "control_upper", car.control_lower, car.control_upper);
  if (!(car.speed_min <= car.speed_max))
    r.fail(Reader::get(n, "speed_max").IsDefined() ? Reader::get(n, "speed_max") : n,
           "robot.speed_max", "is below speed_min");
}

/// The robot: its model, the model's parameters, the integrator.
inline std::size_t robot(const Reader& r, const YAML::Node& n, Scenario& s) {
  if (!n.IsMap()) r.fail(n, "robot", "must be a map (key: value)");
  if (!Reader::get(n, "model").IsDefined()) r.fail(n, "robot.model", "missing (required)");
  const std::string model = r.choice(
      Reader::get(n, "model"), "robot.model",
      {"single_integrator", "double_integrator", "second_order_car", "fuel_car", "quadcopter"});
  const YAML::Node integ = Reader::get(n, "integrator");
  if (integ.IsDefined())
    s.integrator = r.choice(integ, "robot.integrator", {"rk4", "euler"}) == "rk4"
                       ? IntegratorKind::rk4
                       : IntegratorKind::euler;
  const auto dimension = [&] {
    return r.integer(Reader::get(n, "dimension"), "robot.dimension", 2, 3);
  };
  if (model == "single_integrator") {
    r.map(n, "robot", {"model", "dimension"}, {"integrator", "control_lower", "control_upper"});
    const auto make = [&](auto p) {
      vector_param(r, n, "control_lower", p.control_lower);
      vector_param(r, n, "control_upper", p.control_upper);
      check_ordered(r, n, "control_upper", p.control_lower, p.control_upper);
      s.robot = p;
    };
    if (dimension() == 2)
      make(SingleIntegratorParams<2>{});
    else
      make(SingleIntegratorParams<3>{});
    return dimension();
  }
  if (model == "double_integrator") {
    r.map(n, "robot", {"model", "dimension"},
          {"integrator", "velocity_lower", "velocity_upper", "control_lower", "control_upper",
           "velocity_weight"});
    const auto make = [&](auto p) {
      vector_param(r, n, "velocity_lower", p.velocity_lower);
      vector_param(r, n, "velocity_upper", p.velocity_upper);
      vector_param(r, n, "control_lower", p.control_lower);
      vector_param(r, n, "control_upper", p.control_upper);
      scalar_param(r, n, "velocity_weight", p.velocity_weight);
      check_ordered(r, n, "velocity_upper", p.velocity_lower, p.velocity_upper);
      check_ordered(r, n, "control_upper", p.control_lower, p.control_upper);
      s.robot = p;
    };
    if (dimension() == 2)
      make(DoubleIntegratorParams<2>{});
    else
      make(DoubleIntegratorParams<3>{});
    return dimension();
  }
  if (model == "second_order_car") {
    r.map(n, "robot", {"model"},
          {"integrator", "speed_min", "speed_max", "control_lower", "control_upper",
           "position_weight", "heading_weight", "speed_weight"});
    SecondOrderCarParams p;
    car_params(r, n, p);
    s.robot = p;
    return 2;
  }
  if (model == "fuel_car") {
    r.map(n, "robot", {"model"},
          {"integrator", "speed_min", "speed_max", "control_lower", "control_upper",
           "position_weight", "heading_weight", "speed_weight", "idle_burn", "speed_burn",
           "fuel_capacity", "fuel_weight"});
    FuelCarParams p;
    car_params(r, n, p.car);
    scalar_param(r, n, "idle_burn", p.idle_burn);
    scalar_param(r, n, "speed_burn", p.speed_burn);
    scalar_param(r, n, "fuel_capacity", p.fuel_capacity, true);
    scalar_param(r, n, "fuel_weight", p.fuel_weight);
    s.robot = p;
    return 2;
  }
  r.map(n, "robot", {"model"},
        {"integrator", "mass", "gravity", "inertia", "drag", "speed_max", "tilt_max", "rate_max",
         "max_thrust_to_weight", "torque_max", "position_weight", "velocity_weight",
         "attitude_weight", "rate_weight"});
  QuadcopterParams p;
  scalar_param(r, n, "mass", p.mass, true);
  scalar_param(r, n, "gravity", p.gravity, true);
  vector_param(r, n, "inertia", p.inertia);
  vector_param(r, n, "drag", p.drag);
  scalar_param(r, n, "speed_max", p.speed_max, true);
  scalar_param(r, n, "tilt_max", p.tilt_max, true);
  scalar_param(r, n, "rate_max", p.rate_max, true);
  scalar_param(r, n, "max_thrust_to_weight", p.max_thrust_to_weight, true);
  vector_param(r, n, "torque_max", p.torque_max);
  scalar_param(r, n, "position_weight", p.position_weight);
  scalar_param(r, n, "velocity_weight", p.velocity_weight);
  scalar_param(r, n, "attitude_weight", p.attitude_weight);
  scalar_param(r, n, "rate_weight", p.rate_weight);
  s.robot = p;
  return 3;
}

/// The state dimension of the scenario's model.
inline std::size_t state_dimension(const Scenario& s) {
  return std::visit(
      [](const auto& p) {
        using M = typename sabpi::detail::scenario_model_of<std::decay_t<decltype(p)>>::type;
        return static_cast<std::size_t>(M::State::RowsAtCompileTime);
      },
      s.robot);
}

inline Hidden hidden(const Reader& r, const YAML::Node& n, Scenario& s) {
  Hidden h;
  if (!n.IsDefined()) {
    h.booleans = true;  // no hidden variables: one environment state
    s.environment = Environment::independent_booleans({}, {});
    return h;
  }
  r.map(n, "hidden", {}, {"booleans", "states"});
  if (n.size() != 1) r.fail(n, "hidden", "needs exactly one of booleans, states");
  const std::string kind = n.begin()->first.Scalar();
  const YAML::Node list = n.begin()->second;
  const std::string p = key_path("hidden", kind);
  r.sequence(list, p);
  h.booleans = kind == "booleans";
  if (list.size() == 0) r.fail(list, p, "needs at least one entry");
#ifdef SABPI_FUZZING
  if (list.size() > 10) r.fail(list, p, "at most 10 entries under the fuzzer");
#endif
  if (h.booleans && list.size() > 20)
    r.fail(list, p, "at most 20 independent booleans (2^20 environment states)");
  if (!h.booleans && list.size() > (std::size_t{1} << 20))
    r.fail(list, p, "at most 2^20 environment states");
  std::vector<double> priors;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string ip = index_path(p, i);
    r.map(list[i], ip, {"name", "prior"});
    const std::string nm = r.name(Reader::get(list[i], "name"), key_path(ip, "name"));
    if (std::find(h.names.begin(), h.names.end(), nm) != h.names.end())
      r.fail(Reader::get(list[i], "name"), key_path(ip, "name"), "'" + nm + "' is declared twice");
    h.names.push_back(nm);
    priors.push_back(
        r.number_in(Reader::get(list[i], "prior"), key_path(ip, "prior"), 0, 1, "[0, 1]"));
  }
  if (h.booleans) {
    s.environment = Environment::independent_booleans(h.names, priors);
  } else {
    double sum = 0;
    for (double q : priors) sum += q;
    if (std::abs(sum - 1.0) > probability_sum_tolerance)
      r.fail(list, p, "the priors must sum to 1 (within 1e-9), got " + sabpi::detail::to_text(sum));
    s.environment = Environment(priors, h.names);
  }
  h.size = s.environment.size();
  return h;
}

inline ObservationModel sensor(const Reader& r, const YAML::Node& n, const std::string& path,
                               const Hidden& h, const Scenario& s) {
  if (!n.IsMap()) r.fail(n, path, "must be a map (key: value)");
  if (!Reader::get(n, "type").IsDefined()) r.fail(n, key_path(path, "type"), "missing (required)");
  const std::string type =
      r.choice(Reader::get(n, "type"), key_path(path, "type"), {"boolean", "indicator", "table"});
  if (type == "boolean") {
    r.map(n, path, {"type", "variable", "accuracy"});
    const YAML::Node var = Reader::get(n, "variable");
    if (!h.booleans)
      r.fail(var, key_path(path, "variable"),
             "a boolean sensor needs hidden.booleans (use type: indicator or table with "
             "hidden.states)");
    const std::string v = r.name(var, key_path(path, "variable"));
    const auto it = std::find(h.names.begin(), h.names.end(), v);
    if (it == h.names.end())
      r.fail(var, key_path(path, "variable"), "'" + v + "' is not a hidden variable");
    const double acc =
        r.number_in(Reader::get(n, "accuracy"), key_path(path, "accuracy"), 0, 1, "[0, 1]");
    return boolean_sensor(s.environment, static_cast<std::size_t>(it - h.names.begin()), acc);
  }
  if (type == "indicator") {
    r.map(n, path, {"type", "when", "outcome"});
    const auto holds = condition(r, Reader::get(n, "when"), key_path(path, "when"), h);
    std::vector<std::size_t> hits;
    for (std::size_t e = 0; e < holds.size(); ++e)
      if (holds[e]) hits.push_back(e);
    return indicator_sensor(s.environment, hits,
                            r.name(Reader::get(n, "outcome"), key_path(path, "outcome")));
  }
  r.map(n, path, {"type", "outcomes", "likelihood"});
  ObservationModel m;
  m.outcome_names = r.names(Reader::get(n, "outcomes"), key_path(path, "outcomes"));
  if (m.outcome_names.size() < 2 || m.outcome_names.size() > 16)
    r.fail(Reader::get(n, "outcomes"), key_path(path, "outcomes"), "needs 2 to 16 outcomes");
  const YAML::Node z = Reader::get(n, "likelihood");
  const std::string zp = key_path(path, "likelihood");
  r.sequence(z, zp);
  if (z.size() != m.outcome_names.size())
    r.fail(z, zp, "needs one row per outcome (" + std::to_string(m.outcome_names.size()) + ")");
  m.z.assign(m.outcome_names.size() * h.size, 0.0);
  for (std::size_t o = 0; o < z.size(); ++o) {
    const auto row = r.numbers(z[o], index_path(zp, o), h.size);
    for (std::size_t e = 0; e < h.size; ++e) {
      if (row[e] < 0 || row[e] > 1)
        r.fail(z[o][e], index_path(index_path(zp, o), e),
               "must be in [0, 1], got " + z[o][e].Scalar());
      m.z[o * h.size + e] = row[e];
    }
  }
  for (std::size_t e = 0; e < h.size; ++e) {
    double sum = 0;
    for (std::size_t o = 0; o < z.size(); ++o) sum += m.z[o * h.size + e];
    if (std::abs(sum - 1.0) > probability_sum_tolerance)
      r.fail(z, zp,
             "column " + std::to_string(e) + " (Z(. | " + s.environment.name(e) +
                 ")) must sum to 1, got " + sabpi::detail::to_text(sum));
  }
  return m;
}

inline void check_axes(const Reader& r, const YAML::Node& n, const std::string& path,
                       const Region& region, std::size_t dim) {
  if (region.max_axis() >= static_cast<int>(dim))
    r.fail(n, path,
           "uses state coordinate " + std::to_string(region.max_axis()) + " but the state has " +
               std::to_string(dim) + " (0 to " + std::to_string(dim - 1) + ")");
}

/// The list `key` of `root` (if present): at most 64 maps {name, shape, `third`}, names
/// unique; calls `f(node, path, name, shape)` for each.
template <class F>
void named_regions(const Reader& r, const YAML::Node& root, const char* key, const char* third,
                   std::size_t dim, F&& f) {
  const YAML::Node list = Reader::get(root, key);
  if (!list.IsDefined()) return;
  r.sequence(list, key);
  if (list.size() > 64) r.fail(list, key, "at most 64 entries");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = index_path(key, i);
    const YAML::Node n = list[i];
    r.map(n, p, {"name", "shape", third});
    std::string name = r.name(Reader::get(n, "name"), key_path(p, "name"));
    if (!names.insert(name).second)
      r.fail(Reader::get(n, "name"), key_path(p, "name"),
             "'" + name + "' names two entries of " + key);
    const YAML::Node shape_node = Reader::get(n, "shape");
    Region region = shape(r, shape_node, key_path(p, "shape"));
    check_axes(r, shape_node, key_path(p, "shape"), region, dim);
    f(n, p, std::move(name), std::move(region));
  }
}

/// Reads a whole document into `out`.
inline void document(const Reader& r, const YAML::Node& root, ProblemFile& out) {
  Scenario& s = out.scenario;
  r.map(root, "", {"name", "robot", "workspace", "task", "start", "sample"},
        {"description", "obstacles", "hidden", "regions", "observations", "propositions", "solver",
         "acceptance"});
  s.name = r.name(Reader::get(root, "name"), "name");
  const YAML::Node desc = Reader::get(root, "description");
  if (desc.IsDefined()) r.text(desc, "description");
  const std::size_t position_dim = robot(r, Reader::get(root, "robot"), s);
  const std::size_t dim = state_dimension(s);

  const YAML::Node ws = Reader::get(root, "workspace");
  r.map(ws, "workspace", {"lower", "upper"});
  s.workspace_lower = r.numbers(Reader::get(ws, "lower"), "workspace.lower", position_dim);
  s.workspace_upper = r.numbers(Reader::get(ws, "upper"), "workspace.upper", position_dim);
  for (std::size_t i = 0; i < position_dim; ++i)
    if (!(s.workspace_lower[i] < s.workspace_upper[i]))
      r.fail(Reader::get(ws, "upper")[i], index_path("workspace.upper", i),
             "must exceed workspace.lower[" + std::to_string(i) +
                 "] = " + sabpi::detail::to_text(s.workspace_lower[i]));

  const YAML::Node obstacles = Reader::get(root, "obstacles");
  if (obstacles.IsDefined()) {
    r.sequence(obstacles, "obstacles");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const std::string p = index_path("obstacles", i);
      s.obstacles.push_back(shape(r, obstacles[i], p));
      check_axes(r, obstacles[i], p, s.obstacles.back(), dim);
    }
  }

  const Hidden h = hidden(r, Reader::get(root, "hidden"), s);

  named_regions(r, root, "regions", "label", dim,
                [&](const YAML::Node& n, const std::string& p, std::string name, Region shape) {
                  ScenarioRegion region{std::move(name), std::move(shape), {}, {}};
                  const YAML::Node label = Reader::get(n, "label");
                  const std::string lp = key_path(p, "label");
                  if (label.IsSequence()) {
                    region.label = r.names(label, lp);
                  } else if (label.IsMap()) {
                    for (auto it = label.begin(); it != label.end(); ++it) {
                      const std::string prop = r.name(it->first, lp);
                      const std::string pp = key_path(lp, prop);
                      for (const auto& known : region.label)
                        if (known == prop) r.fail(it->first, pp, "duplicate key");
                      for (const auto& hp : region.hidden)
                        if (hp.proposition == prop) r.fail(it->first, pp, "duplicate key");
                      const auto holds = condition(r, it->second, pp, h);
                      if (std::all_of(holds.begin(), holds.end(), [](bool b) { return b; }))
                        region.label.push_back(prop);
                      else
                        region.hidden.push_back({prop, holds});
                    }
                  } else {
                    r.fail(label, lp,
                           "must be a list of propositions [a, b] or a map proposition: condition");
                  }
                  s.regions.push_back(std::move(region));
                });
  named_regions(r, root, "observations", "sensor", dim,
                [&](const YAML::Node& n, const std::string& p, std::string name, Region shape) {
                  ObservationModel model =
                      sensor(r, Reader::get(n, "sensor"), key_path(p, "sensor"), h, s);
                  s.observations.push_back({std::move(name), std::move(shape), std::move(model)});
                });

  const YAML::Node props = Reader::get(root, "propositions");
  if (props.IsDefined()) s.propositions = r.names(props, "propositions");

  s.task = r.text(Reader::get(root, "task"), "task");
  s.start = r.numbers(Reader::get(root, "start"), "start", dim);
  const YAML::Node sample = Reader::get(root, "sample");
  r.map(sample, "sample", {"lower", "upper"});
  s.sample_lower = r.numbers(Reader::get(sample, "lower"), "sample.lower", dim);
  s.sample_upper = r.numbers(Reader::get(sample, "upper"), "sample.upper", dim);
  for (std::size_t i = 0; i < dim; ++i)
    if (!(s.sample_lower[i] <= s.sample_upper[i]))
      r.fail(Reader::get(sample, "upper")[i], index_path("sample.upper", i),
             "is below sample.lower[" + std::to_string(i) +
                 "] = " + sabpi::detail::to_text(s.sample_lower[i]));

  const YAML::Node solver = Reader::get(root, "solver");
  if (solver.IsDefined()) {
    r.map(solver, "solver", {}, {"k", "c", "t_prop", "dt", "nn_approximation", "seed"});
    const auto opt = [&](std::string_view key) { return Reader::get(solver, key); };
    if (opt("k").IsDefined())
      s.solver.k = r.integer(opt("k"), "solver.k", 1, std::uint64_t{1} << 40);
    if (opt("c").IsDefined()) {
      s.solver.c = r.number(opt("c"), "solver.c");
      if (*s.solver.c < 0) r.fail(opt("c"), "solver.c", "must be >= 0");
    }
    if (opt("dt").IsDefined()) s.solver.dt = r.positive(opt("dt"), "solver.dt");
    if (opt("t_prop").IsDefined()) {
      s.solver.t_prop = r.positive(opt("t_prop"), "solver.t_prop");
      if (*s.solver.t_prop < s.solver.dt.value_or(0.05))
        r.fail(opt("t_prop"), "solver.t_prop", "must be >= dt");
    }
    if (opt("nn_approximation").IsDefined()) {
      s.solver.nn_approximation = r.number(opt("nn_approximation"), "solver.nn_approximation");
      if (*s.solver.nn_approximation < 0)
        r.fail(opt("nn_approximation"), "solver.nn_approximation", "must be >= 0");
    }
    if (opt("seed").IsDefined())
      s.solver.seed = r.integer(opt("seed"), "solver.seed", 0, ~std::uint64_t{0});
  }

  const YAML::Node acceptance = Reader::get(root, "acceptance");
  if (acceptance.IsDefined())
    s.acceptance = r.choice(acceptance, "acceptance", {"absorbing", "trace"}) == "absorbing"
                       ? Acceptance::absorbing
                       : Acceptance::trace;

  // What only the built problem can tell: the task's syntax and atoms, the start's validity.
  const auto at = [&](const std::string& field) {
    for (const char* key : {"start", "sample", "task", "robot", "workspace"})
      if (field.rfind(key, 0) == 0) return Reader::get(root, key);
    return root;
  };
#ifdef SABPI_FUZZING
  // Keep one fuzz input fast: the DFA of a large formula can take seconds under ASan.
  try {
    const auto f = ltlf::parse(s.task);
    if (f.size() > 24 || ltlf::atoms(f).size() > 6)
      r.fail(Reader::get(root, "task"), "task", "too large for the fuzzer");
  } catch (const ltlf::ParseError&) {
  }
#endif
  try {
    with_problem(s, [](auto) { return 0; });
  } catch (const ltlf::ParseError& e) {
    r.fail(Reader::get(root, "task"), "task", std::string("not an LTLf formula: ") + e.what());
  } catch (const UnknownAtomError& e) {
    r.fail(Reader::get(root, "task"), "task",
           std::string(e.what()) + " (list atoms no region carries under 'propositions')");
  } catch (const ValidationError& e) {
    if (e.field() == "start")
      r.fail(Reader::get(root, "start"), "start",
             "is not a valid state of the robot (outside its limits or inside an obstacle)");
    r.fail(at(e.field()), e.field(), e.what());
  }
}

}  // namespace problem_file

/// Reads the problem file `text` (named `path` in messages). Throws ProblemFileError.
inline ProblemFile parse_problem(std::string_view text, const std::string& path) {
  ProblemFile out;
  out.path = path;
  out.content_hash = content_hash(text);
  const problem_file::Reader reader(path);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    std::string where = path;
    if (e.mark.line >= 0)
      where += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    throw ProblemFileError(where + ": not valid YAML: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) throw ProblemFileError(path + ": the file is empty");
  try {
    problem_file::document(reader, root, out);
  } catch (const YAML::Exception& e) {
    throw ProblemFileError(path + ": " + e.what());
  }
  return out;
}

/// Reads the problem file at `path`. Throws ProblemFileError (unreadable or invalid file).
inline ProblemFile read_problem_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ProblemFileError("cannot read the problem file '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ProblemFileError("cannot read the problem file '" + path + "'");
  return parse_problem(text.str(), path);
}

/// \brief Applies a command line's `--acceptance` ("absorbing", "trace"; empty: none) to
/// `file`. A reading other than the file's own is part of the problem a policy is made for,
/// so it is appended to the content hash ("+trace", "+absorbing").
inline void override_acceptance(ProblemFile& file, const std::string& acceptance) {
  if (acceptance.empty()) return;
  const Acceptance a = acceptance == "trace" ? Acceptance::trace : Acceptance::absorbing;
  if (a == file.scenario.acceptance) return;
  file.scenario.acceptance = a;
  file.content_hash += "+" + acceptance;
}

/// \brief Reads `path` for a command's `--problem FILE`: solver parameters the file fixes are
/// applied to `params` (and `seed`) unless the command line gave the same option
/// (`--k`, `--c`, `--t-prop`, `--dt`, `--nn-approximation`, `--seed`), which wins.
/// `acceptance` is the command line's `--acceptance` (empty: the file's).
template <class Params>
ProblemFile load_problem_option(const CLI::App& cmd, const std::string& path, Params& params,
                                std::uint64_t& seed, const std::string& acceptance = {}) {
  ProblemFile file = read_problem_file(path);
  const ScenarioSolver& s = file.scenario.solver;
  const auto given = [&](const char* option) { return cmd.count(option) > 0; };
  if (s.k && !given("--k")) params.k = *s.k;
  if (s.c && !given("--c")) params.c = *s.c;
  if (s.t_prop && !given("--t-prop")) params.t_prop = *s.t_prop;
  if (s.dt && !given("--dt")) params.dt = *s.dt;
  if (s.nn_approximation && !given("--nn-approximation"))
    params.nn_approximation = *s.nn_approximation;
  if (s.seed && !given("--seed")) seed = *s.seed;
  override_acceptance(file, acceptance);
  return file;
}

}  // namespace sabpi::cli

namespace sabpi::cli {

/// \brief The problem files of `sabpi bench --problems`, by their `name` (the grid's
/// environment name for their runs). `load` replaces the set; a name given twice is an error.
class BenchProblems {
 public:
  static BenchProblems& instance() {
    static BenchProblems problems;
    return problems;
  }
  std::vector<std::string> load(const std::vector<std::string>& paths) {
    files_.clear();
    std::vector<std::string> names;
    for (const std::string& path : paths) {
      ProblemFile f = read_problem_file(path);
      const std::string name = f.scenario.name;
      if (!files_.emplace(name, std::move(f)).second)
        throw ProblemFileError(path + ": name: '" + name + "' names two problem files");
      names.push_back(name);
    }
    return names;
  }
  /// The file loaded under `name`, or nullptr (a built-in environment).
  const ProblemFile* find(const std::string& name) const {
    const auto it = files_.find(name);
    return it == files_.end() ? nullptr : &it->second;
  }

 private:
  std::map<std::string, ProblemFile> files_;
};

}  // namespace sabpi::cli
