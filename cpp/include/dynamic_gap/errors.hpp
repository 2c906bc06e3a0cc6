/// @file errors.hpp
/// @brief The two exception types of the core (bound to Python as ValueError subclasses).
///
/// Bad configuration or malformed input that a caller could have checked throws; expected
/// outcomes of planning (no gaps, stale data) are reported as a Status with a reason instead.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dynamic_gap {

/// @brief A configuration field has a value outside its valid range.
class InvalidConfig : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// @brief An input (scan, ego state, time) is malformed.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {
template <typename T>
std::string describe(std::string_view field, std::string_view rule, const T& value) {
  std::ostringstream os;
  os << field << " must be " << rule << " (got " << value << ")";
  return os.str();
}
}  // namespace detail

/// @brief Throws InvalidConfig "field must be rule (got value)" unless ok. The names are views,
///        so a check that passes builds no string (they run on every cycle).
template <typename T>
void require_config(bool ok, std::string_view field, std::string_view rule, const T& value) {
  if (!ok) throw InvalidConfig(detail::describe(field, rule, value));
}

/// @brief Throws InvalidInput "field must be rule (got value)" unless ok.
template <typename T>
void require_input(bool ok, std::string_view field, std::string_view rule, const T& value) {
  if (!ok) throw InvalidInput(detail::describe(field, rule, value));
}

}  // namespace dynamic_gap
