// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `write_policy_json`: a policy tree as JSON (format "sabpi-policy", version 1), with the
/// names the model gives its environment states, observation regions and outcomes. The
/// schema is documented field by field in docs/policy-json.md.

#include <bit>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sabpi/io/json_writer.hpp"
#include "sabpi/policy/policy.hpp"

namespace sabpi {

/// What `write_policy_json` reads from a model: its environment (names and prior) and its
/// observation regions (names and outcome names). Satisfied by `PoHmm`.
template <class M>
concept PolicyJsonModel = requires(const M& m, std::size_t e) {
  { m.environment().size() } -> std::convertible_to<std::size_t>;
  { m.environment().name(e) } -> std::convertible_to<std::string>;
  { m.environment().prior(e) } -> std::convertible_to<double>;
  { m.observation_regions().size() } -> std::convertible_to<std::size_t>;
  { m.observation_regions()[e].name } -> std::convertible_to<std::string>;
  { m.observation_regions()[e].model.outcome_names[e] } -> std::convertible_to<std::string>;
};

/// What a policy was made for: the problem's name and a hash of its content (for a problem
/// file, `sabpi::cli::content_hash` of its bytes; empty for a built-in benchmark). Written as
/// the policy's "problem" member when `name` is not empty.
struct PolicySource {
  std::string name;
  std::string hash;
};

namespace detail {

template <class Vector>
void write_json_vector(JsonWriter& w, const Vector& v) {
  w.begin_array();
  for (Eigen::Index i = 0; i < v.size(); ++i) w.value(static_cast<double>(v[i]));
  w.end_array();
}

}  // namespace detail

/// \brief Writes `policy` as one JSON object (docs/policy-json.md), naming environment
/// states, observation regions and outcomes as `model` does.
///
/// Each node's "value" is `policy.value_of(i)`, the exact success probability of the subtree
/// below it; the top-level "value" is `policy.value()`. An observed node also lists, under
/// "observations", the region and outcome name of each observation its outcome code packs
/// (regions newly set in its memory, lowest index first, mixed radix as in `PoHmm`).
/// `indent` > 0 pretty-prints. Throws `std::logic_error` only on a policy inconsistent with
/// the model (a belief entry or memory bit the model does not name).
template <class State, class Control, class Model>
requires PolicyJsonModel<Model>
void write_policy_json(std::ostream& out, const Policy<State, Control>& policy, const Model& model,
                       int indent = 0, const PolicySource& source = {}) {
  const auto& env = model.environment();
  const auto& regions = model.observation_regions();
  const auto region_name = [&](std::size_t k) -> const std::string& {
    if (k >= regions.size())
      throw std::logic_error("write_policy_json: memory bit " + std::to_string(k) +
                             " names no observation region");
    return regions[k].name;
  };

  // Parents, to tell which observation regions a node's arrival newly visited.
  std::vector<std::size_t> parent(policy.size(), 0);
  for (std::size_t i = 0; i < policy.size(); ++i) {
    const auto& n = policy.node(i);
    for (std::uint32_t c = n.first_child; c < n.first_child + n.num_children; ++c) parent[c] = i;
  }

  JsonWriter w(out, indent);
  w.begin_object();
  w.member("format", "sabpi-policy");
  w.member("version", 1);
  if (!source.name.empty()) {
    w.key("problem").begin_object().member("name", source.name);
    if (source.hash.empty())
      w.key("hash").value(nullptr);
    else
      w.member("hash", source.hash);
    w.end_object();
  }
  w.member("value", policy.value());
  w.member("dt", policy.dt());
  w.key("start");
  detail::write_json_vector(w, policy.start());

  w.key("environment").begin_object();
  w.key("states").begin_array();
  for (std::size_t e = 0; e < env.size(); ++e) w.value(std::string(env.name(e)));
  w.end_array();
  w.key("prior").begin_array();
  for (std::size_t e = 0; e < env.size(); ++e) w.value(static_cast<double>(env.prior(e)));
  w.end_array();
  w.end_object();

  w.key("observation_regions").begin_array();
  for (std::size_t k = 0; k < regions.size(); ++k) {
    w.begin_object().member("name", std::string(regions[k].name));
    w.key("outcomes").begin_array();
    for (const auto& o : regions[k].model.outcome_names) w.value(std::string(o));
    w.end_array().end_object();
  }
  w.end_array();

  w.key("nodes").begin_array();
  for (std::size_t i = 0; i < policy.size(); ++i) {
    const auto& n = policy.node(i);
    w.begin_object();
    w.member("id", i);
    w.member("value", policy.value_of(i));
    w.member("probability", n.probability);
    w.member("accepted", n.accepted);
    w.member("trapped", n.trapped);
    w.key("memory").begin_array();
    for (std::uint64_t bits = n.memory; bits; bits &= bits - 1)
      w.value(region_name(static_cast<std::size_t>(std::countr_zero(bits))));
    w.end_array();
    w.member("observed", n.observed);
    w.member("outcome", n.outcome);

    w.key("observations").begin_array();
    if (n.observed) {
      const std::uint64_t fresh = i == 0 ? n.memory : n.memory & ~policy.node(parent[i]).memory;
      std::uint32_t code = n.outcome;
      for (std::uint64_t bits = fresh; bits; bits &= bits - 1) {
        const auto k = static_cast<std::size_t>(std::countr_zero(bits));
        const std::string& region = region_name(k);
        const auto& names = regions[k].model.outcome_names;
        const auto radix = static_cast<std::uint32_t>(names.size());
        w.begin_object().member("region", region).member("outcome", names[code % radix]);
        w.end_object();
        code /= radix;
      }
    }
    w.end_array();

    w.key("belief").begin_array();
    for (const BeliefEntry& b : policy.belief(i)) {
      if (b.env >= env.size())
        throw std::logic_error("write_policy_json: belief entry for environment state " +
                               std::to_string(b.env) + ", which the model does not name");
      w.begin_object();
      w.member("env", std::string(env.name(b.env)));
      w.member("q", b.q);
      w.member("p", b.p);
      w.end_object();
    }
    w.end_array();

    w.key("x");
    detail::write_json_vector(w, n.x);
    w.key("action");
    if (n.acts) {
      w.begin_object();
      w.key("u");
      detail::write_json_vector(w, n.u);
      w.member("steps", n.steps);
      w.member("duration", static_cast<double>(n.steps) * policy.dt());
      w.end_object();
    } else {
      w.value(nullptr);
    }
    w.key("children").begin_array();
    for (std::uint32_t c = n.first_child; c < n.first_child + n.num_children; ++c) w.value(c);
    w.end_array();
    w.end_object();
  }
  w.end_array();
  w.end_object();
  out << '\n';
}

}  // namespace sabpi
