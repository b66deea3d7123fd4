// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Reads a policy written by `write_policy_json` (docs/policy-json.md, format "sabpi-policy",
/// version 1) back into a `sabpi::Policy` for the problem it was made for. Every error names
/// the file and the JSON path (`nodes[3].action.steps: must be an integer >= 1`) and is thrown
/// as `PolicyFileError` (a `UsageError`: status 2).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sabpi/policy/policy.hpp>

#include "command_registry.hpp"

namespace sabpi::cli {

/// A malformed policy file, or one made for another problem (status 2).
class PolicyFileError : public UsageError {
 public:
  using UsageError::UsageError;
};

/// A policy read from a file, with what it says about itself.
template <class State, class Control>
struct PolicyFile {
  Policy<State, Control> policy;
  double stored_value = 0;   ///< the file's top-level "value"
  std::string problem;       ///< the file's problem.name ("" when absent)
  std::string problem_hash;  ///< the file's problem.hash ("" when absent or null)
};

namespace policy_file {

using Json = nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw PolicyFileError(file_ + ": " + (path.empty() ? "(top level)" : path) + ": " + what);
  }
  const Json& at(const Json& j, const std::string& path, const char* key) const {
    if (!j.is_object()) fail(path, "must be an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(join(path, key), "missing (required)");
    return *it;
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }
  double number(const Json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "must be finite");
    return v;
  }
  double probability(const Json& j, const std::string& path) const {
    const double v = number(j, path);
    if (v < 0 || v > 1) fail(path, "must be in [0, 1]");
    return v;
  }
  std::uint64_t integer(const Json& j, const std::string& path, std::uint64_t max) const {
    if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0))
      fail(path, "must be an integer >= 0");
    const auto v = j.get<std::uint64_t>();
    if (v > max) fail(path, "must be at most " + std::to_string(max));
    return v;
  }
  bool boolean(const Json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "must be true or false");
    return j.get<bool>();
  }
  const std::string& text(const Json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "must be a string");
    return j.get_ref<const std::string&>();
  }
  const Json& array(const Json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "must be an array");
    return j;
  }
  template <class V>
  V vector(const Json& j, const std::string& path) const {
    array(j, path);
    V v;
    if (j.size() != static_cast<std::size_t>(v.size()))
      fail(path, "needs " + std::to_string(v.size()) + " numbers, got " + std::to_string(j.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i)
      v[i] = number(j[static_cast<std::size_t>(i)], index(path, static_cast<std::size_t>(i)));
    return v;
  }

 private:
  std::string file_;
};

}  // namespace policy_file

/// What a caller checks of a policy's `problem` (name, hash) before anything else is read.
using PolicySourceCheck = std::function<void(const std::string& name, const std::string& hash)>;

/// \brief Reads the policy document `text` (named `path` in messages) for `model`, whose
/// environment states and observation regions it must name exactly as the file does.
/// `check_source`, when given, sees the policy's problem name and hash (empty when absent)
/// first and may throw. Throws PolicyFileError.
template <class State, class Control, class Model>
PolicyFile<State, Control> parse_policy(const std::string& text, const std::string& path,
                                        const Model& model,
                                        const PolicySourceCheck& check_source = {}) {
  using Json = nlohmann::json;
  const policy_file::Reader r(path);
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {  // a syntax error, or a number out of double's range
    throw PolicyFileError(path + ": not valid JSON: " + e.what());
  }
  PolicyFile<State, Control> out;
  if (!j.is_object()) r.fail("", "must be a JSON object");
  if (r.text(r.at(j, "", "format"), "format") != "sabpi-policy")
    r.fail("format", "must be \"sabpi-policy\"");
  const Json& version = r.at(j, "", "version");
  if (!version.is_number_integer() || version.get<std::int64_t>() != 1)
    r.fail("version", "this sabpi reads version 1 only, got " + version.dump());
  if (const auto p = j.find("problem"); p != j.end()) {
    out.problem = r.text(r.at(*p, "problem", "name"), "problem.name");
    const Json& hash = r.at(*p, "problem", "hash");
    if (!hash.is_null()) out.problem_hash = r.text(hash, "problem.hash");
  }
  if (check_source) check_source(out.problem, out.problem_hash);
  out.stored_value = r.probability(r.at(j, "", "value"), "value");
  const double dt = r.number(r.at(j, "", "dt"), "dt");
  if (!(dt > 0)) r.fail("dt", "must be > 0");
  const State start = r.template vector<State>(r.at(j, "", "start"), "start");

  // The problem's names, in its order: the file must agree (another problem's policy must not
  // run here by accident).
  const auto& env = model.environment();
  const Json& states =
      r.array(r.at(r.at(j, "", "environment"), "environment", "states"), "environment.states");
  std::vector<std::string> env_names;
  for (std::size_t e = 0; e < states.size(); ++e)
    env_names.push_back(r.text(states[e], "environment.states[" + std::to_string(e) + "]"));
  std::vector<std::string> model_env;
  for (std::size_t e = 0; e < env.size(); ++e) model_env.push_back(env.name(e));
  if (env_names != model_env)
    r.fail("environment.states",
           "the policy's environment states differ from the problem's: a policy for another "
           "problem");
  const auto& regions = model.observation_regions();
  const Json& obs = r.array(r.at(j, "", "observation_regions"), "observation_regions");
  if (obs.size() != regions.size())
    r.fail("observation_regions",
           "the policy names " + std::to_string(obs.size()) + " observation regions, the problem " +
               std::to_string(regions.size()) + ": a policy for another problem");
  for (std::size_t k = 0; k < obs.size(); ++k) {
    const std::string p = "observation_regions[" + std::to_string(k) + "]";
    if (r.text(r.at(obs[k], p, "name"), p + ".name") != regions[k].name)
      r.fail(p + ".name", "is not the problem's observation region '" + regions[k].name + "'");
  }

  Policy<State, Control> policy(start, dt);
  const Json& nodes = r.array(r.at(j, "", "nodes"), "nodes");
  if (nodes.empty()) r.fail("nodes", "needs at least the start node");
  if (nodes.size() > std::numeric_limits<std::uint32_t>::max() / 2)
    r.fail("nodes", "too many nodes");
  std::vector<std::uint32_t> parent_of(nodes.size(), std::numeric_limits<std::uint32_t>::max());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string p = "nodes[" + std::to_string(i) + "]";
    const Json& n = nodes[i];
    typename Policy<State, Control>::Node node{};
    if (r.integer(r.at(n, p, "id"), p + ".id", nodes.size()) != i)
      r.fail(p + ".id", "must be " + std::to_string(i) + " (nodes are listed in id order)");
    node.probability = r.probability(r.at(n, p, "probability"), p + ".probability");
    node.accepted = r.probability(r.at(n, p, "accepted"), p + ".accepted");
    node.trapped = r.probability(r.at(n, p, "trapped"), p + ".trapped");
    const Json& memory = r.array(r.at(n, p, "memory"), p + ".memory");
    for (std::size_t m = 0; m < memory.size(); ++m) {
      const std::string& name = r.text(memory[m], p + ".memory[" + std::to_string(m) + "]");
      const auto it = std::find_if(regions.begin(), regions.end(),
                                   [&](const auto& reg) { return reg.name == name; });
      if (it == regions.end())
        r.fail(p + ".memory[" + std::to_string(m) + "]",
               "'" + name + "' is not an observation region of the problem");
      node.memory |= std::uint64_t{1} << static_cast<unsigned>(it - regions.begin());
    }
    node.observed = r.boolean(r.at(n, p, "observed"), p + ".observed");
    node.outcome = static_cast<std::uint32_t>(r.integer(r.at(n, p, "outcome"), p + ".outcome",
                                                        std::numeric_limits<std::uint32_t>::max()));
    const Json& belief = r.array(r.at(n, p, "belief"), p + ".belief");
    node.belief_offset = static_cast<std::uint32_t>(policy.beliefs().size());
    node.belief_count = static_cast<std::uint32_t>(belief.size());
    for (std::size_t b = 0; b < belief.size(); ++b) {
      const std::string bp = p + ".belief[" + std::to_string(b) + "]";
      const std::string& name = r.text(r.at(belief[b], bp, "env"), bp + ".env");
      const auto it = std::find(model_env.begin(), model_env.end(), name);
      if (it == model_env.end()) r.fail(bp + ".env", "'" + name + "' is not an environment state");
      BeliefEntry entry{};
      entry.env = static_cast<std::uint32_t>(it - model_env.begin());
      entry.q = static_cast<AutomatonState>(r.integer(r.at(belief[b], bp, "q"), bp + ".q",
                                                      std::numeric_limits<AutomatonState>::max()));
      entry.p = r.probability(r.at(belief[b], bp, "p"), bp + ".p");
      policy.beliefs().push_back(entry);
    }
    node.x = r.template vector<State>(r.at(n, p, "x"), p + ".x");
    const Json& action = r.at(n, p, "action");
    node.acts = !action.is_null();
    if (node.acts) {
      node.u = r.template vector<Control>(r.at(action, p + ".action", "u"), p + ".action.u");
      node.steps = static_cast<std::uint32_t>(r.integer(
          r.at(action, p + ".action", "steps"), p + ".action.steps", std::uint64_t{1} << 30));
      if (node.steps == 0) r.fail(p + ".action.steps", "must be at least 1");
    }
    const Json& children = r.array(r.at(n, p, "children"), p + ".children");
    if (node.acts != !children.empty())
      r.fail(p + ".children", node.acts ? "a node that acts needs children"
                                        : "a node that stops (action null) has no children");
    for (std::size_t c = 0; c < children.size(); ++c) {
      const std::string cp = p + ".children[" + std::to_string(c) + "]";
      const auto id = r.integer(children[c], cp, nodes.size() - 1);
      if (c == 0) node.first_child = static_cast<std::uint32_t>(id);
      if (id != node.first_child + c) r.fail(cp, "children must be consecutive ids");
      if (id <= i) r.fail(cp, "a child must follow its parent");
      if (parent_of[id] != std::numeric_limits<std::uint32_t>::max())
        r.fail(cp, "node " + std::to_string(id) + " has two parents");
      parent_of[id] = static_cast<std::uint32_t>(i);
    }
    node.num_children = static_cast<std::uint32_t>(children.size());
    policy.nodes().push_back(node);
  }
  for (std::size_t i = 1; i < nodes.size(); ++i)
    if (parent_of[i] == std::numeric_limits<std::uint32_t>::max())
      r.fail("nodes[" + std::to_string(i) + "]", "is no node's child");
  out.policy = std::move(policy);
  return out;
}

/// Reads the policy file at `path` for `model`. Throws PolicyFileError.
template <class State, class Control, class Model>
PolicyFile<State, Control> read_policy_file(const std::string& path, const Model& model,
                                            const PolicySourceCheck& check_source = {}) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PolicyFileError("cannot read the policy file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_policy<State, Control>(text.str(), path, model, check_source);
}

}  // namespace sabpi::cli
