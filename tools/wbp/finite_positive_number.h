#pragma once
/// @file
/// A CLI11 check for options that must be finite numbers > 0 (tolerances, seconds, counts).
/// CLI::PositiveNumber lets "nan" through: every comparison with NaN is false, so its
/// `number <= 0` test never fails, and the option then read as "not given".

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace wbp::cli {

/// Accepts a number that is finite and > 0; the message names the value otherwise.
inline CLI::Validator FinitePositiveNumber() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(input, value))
          return "Value " + input + " could not be converted to a number";
        if (!std::isfinite(value) || !(value > 0.0))
          return "Value " + input + " is not a finite number greater than 0";
        return std::string();
      },
      "FINITE POSITIVE");
}

}  // namespace wbp::cli
