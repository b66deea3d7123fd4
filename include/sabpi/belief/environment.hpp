// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The hidden environment: a finite set E of environment states with a joint prior, and the
/// observation models Z_k(o | e) of docs/semantics.md.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sabpi/core/validation.hpp"

namespace sabpi {

/// Tolerance on the sums of probability vectors given by the user (prior, Z columns).
inline constexpr double probability_sum_tolerance = 1e-9;

/// \brief A finite set of environment states with a joint prior b0(e).
///
/// For k independent hidden booleans (`independent_booleans`), e is a bitmask: bit i set iff
/// variable i is true, and |E| = 2^k.
class Environment {
 public:
  /// A general joint prior; `names[e]` (optional) names each environment state.
  explicit Environment(std::vector<double> prior, std::vector<std::string> names = {})
      : prior_(std::move(prior)), names_(std::move(names)) {
    detail::require(!prior_.empty(), "prior", prior_.size(), "needs at least one state");
    double sum = 0;
    for (std::size_t e = 0; e < prior_.size(); ++e) {
      const std::string field = "prior[" + std::to_string(e) + "]";
      detail::require(!std::isnan(prior_[e]), field, prior_[e], "is NaN");
      detail::require(prior_[e] >= 0, field, prior_[e], "is negative");
      sum += prior_[e];
    }
    detail::require(std::abs(sum - 1.0) <= probability_sum_tolerance, "sum(prior)", sum,
                    "must be 1 within 1e-9");
    if (names_.empty())
      for (std::size_t e = 0; e < prior_.size(); ++e)
        names_.push_back(std::string("e").append(std::to_string(e)));
    detail::require(names_.size() == prior_.size(), "names", names_.size(),
                    "needs one name per environment state (" + std::to_string(prior_.size()) + ")");
  }

  std::size_t size() const { return prior_.size(); }
  double prior(std::size_t e) const { return prior_[e]; }
  const std::vector<double>& prior() const { return prior_; }
  const std::string& name(std::size_t e) const { return names_[e]; }

  /// The names of the independent boolean variables, when built by `independent_booleans`.
  const std::vector<std::string>& variables() const { return variables_; }

  /// k independent booleans with P(variable i) = p_true[i]; |E| = 2^k.
  static Environment independent_booleans(std::vector<std::string> variables,
                                          const std::vector<double>& p_true) {
    detail::require(
        variables.size() == p_true.size(), "p_true", p_true.size(),
        "needs one probability per variable (" + std::to_string(variables.size()) + ")");
    detail::require(variables.size() <= 20, "variables", variables.size(),
                    "at most 20 independent booleans (2^20 environment states)");
    for (std::size_t i = 0; i < p_true.size(); ++i) {
      const std::string field = "p_true[" + std::to_string(i) + "]";
      detail::require(!std::isnan(p_true[i]), field, p_true[i], "is NaN");
      detail::require(p_true[i] >= 0 && p_true[i] <= 1, field, p_true[i], "must lie in [0, 1]");
    }
    const std::size_t n = std::size_t{1} << variables.size();
    std::vector<double> prior(n, 1.0);
    std::vector<std::string> names(n);
    for (std::size_t e = 0; e < n; ++e) {
      for (std::size_t i = 0; i < variables.size(); ++i) {
        const bool on = (e >> i) & 1U;
        prior[e] *= on ? p_true[i] : 1.0 - p_true[i];
        if (i) names[e].append(",");
        if (!on) names[e].append("!");
        names[e].append(variables[i]);
      }
    }
    Environment env(std::move(prior), std::move(names));
    env.variables_ = std::move(variables);
    return env;
  }

 private:
  std::vector<double> prior_;
  std::vector<std::string> names_;
  std::vector<std::string> variables_;
};

/// \brief An observation model Z(o | e): `outcomes` results, each column over o sums to 1.
struct ObservationModel {
  std::vector<std::string> outcome_names;
  std::vector<double> z;  ///< z[o * |E| + e] = Z(o | e)

  std::size_t num_outcomes() const { return outcome_names.size(); }
  double operator()(std::size_t o, std::size_t e, std::size_t num_env) const {
    return z[o * num_env + e];
  }

  /// Throws ValidationError unless Z is |outcomes| x |E|, in [0, 1], columns summing to 1.
  void validate(std::size_t num_env, const std::string& where) const {
    detail::require(!outcome_names.empty(), where + ".outcomes", 0, "needs at least one outcome");
    detail::require(
        z.size() == outcome_names.size() * num_env, where + ".z", z.size(),
        "needs |outcomes| x |E| = " + std::to_string(outcome_names.size() * num_env) + " entries");
    for (std::size_t e = 0; e < num_env; ++e) {
      double sum = 0;
      for (std::size_t o = 0; o < outcome_names.size(); ++o) {
        const double v = z[o * num_env + e];
        const std::string field = where + ".Z(" + std::to_string(o) + "|" + std::to_string(e) + ")";
        detail::require(!std::isnan(v) && v >= 0 && v <= 1, field, v, "must lie in [0, 1]");
        sum += v;
      }
      detail::require(std::abs(sum - 1.0) <= probability_sum_tolerance,
                      where + ".column[" + std::to_string(e) + "]", sum,
                      "Z(. | e) must sum to 1 within 1e-9");
    }
  }
};

/// A noisy sensor of boolean variable `var`: reports the truth with probability `accuracy`.
/// Outcome 0 is "not var", outcome 1 is "var".
inline ObservationModel boolean_sensor(const Environment& env, std::size_t var, double accuracy) {
  detail::require(var < env.variables().size(), "sensor.var", var,
                  "names no variable of the environment");
  detail::require(accuracy >= 0 && accuracy <= 1, "sensor.accuracy", accuracy,
                  "must lie in [0, 1]");
  const std::string& name = env.variables()[var];
  ObservationModel m{{"!" + name, name}, std::vector<double>(2 * env.size())};
  for (std::size_t e = 0; e < env.size(); ++e) {
    const bool on = (e >> var) & 1U;
    m.z[1 * env.size() + e] = on ? accuracy : 1 - accuracy;
    m.z[0 * env.size() + e] = on ? 1 - accuracy : accuracy;
  }
  return m;
}

/// A perfect sensor of "is the environment state one of `hits`" (outcome 1) or not (0).
inline ObservationModel indicator_sensor(const Environment& env,
                                         const std::vector<std::size_t>& hits, std::string name) {
  ObservationModel m{{"!" + name, name}, std::vector<double>(2 * env.size(), 0.0)};
  for (std::size_t e = 0; e < env.size(); ++e) m.z[e] = 1;
  for (auto e : hits) {
    detail::require(e < env.size(), "sensor.hits", e, "is not an environment state");
    m.z[e] = 0;
    m.z[env.size() + e] = 1;
  }
  return m;
}

}  // namespace sabpi
