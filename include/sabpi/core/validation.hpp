// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The error every problem and solver constructor throws for bad input.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace sabpi {

/// \brief Thrown when a problem, model or solver is built from invalid input.
///
/// `field()` names the offending field (e.g. `prior[2]`, `params.dt`), `value()` shows the
/// bad value as text, and `what()` is one line combining both with the reason.
class ValidationError : public std::invalid_argument {
 public:
  ValidationError(std::string field, std::string value, const std::string& reason)
      : std::invalid_argument(field + " = " + value + ": " + reason),
        field_(std::move(field)),
        value_(std::move(value)) {}

  const std::string& field() const noexcept { return field_; }
  const std::string& value() const noexcept { return value_; }

 private:
  std::string field_;
  std::string value_;
};

namespace detail {

template <class T>
std::string to_text(const T& value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

/// Throws a ValidationError naming `field` unless `ok`.
template <class T>
void require(bool ok, const std::string& field, const T& value, const std::string& reason) {
  if (!ok) throw ValidationError(field, to_text(value), reason);
}

inline void require_finite(double value, const std::string& field) {
  require(std::isfinite(value), field, value, "must be a finite number");
}

}  // namespace detail
}  // namespace sabpi
