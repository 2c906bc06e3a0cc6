/// @file config_testing.hpp
/// @brief Test utility: the message a config's validate() throws.
#pragma once

#include <string>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap::testing {

/// The InvalidConfig message of config.validate(), or "no throw".
template <typename Config>
std::string validation_error(const Config& config) {
  try {
    config.validate();
  } catch (const InvalidConfig& e) {
    return e.what();
  }
  return "no throw";
}

/// The same for a default Config changed by set(config).
template <typename Config, typename Set>
std::string validation_error_after(Set set) {
  Config config;
  set(config);
  return validation_error(config);
}

}  // namespace dynamic_gap::testing
