// SPDX-License-Identifier: MIT
// Error types and exit codes. Input errors (bad decks, bad meshes) exit with code 2; numerical failures with
// code 3; a run that ends with its energy audit outside a limit (solver/energy_audit.hpp) with code 5.
#pragma once
#include <stdexcept>
#include <string>

namespace meniscus {

/// A problem with what the user gave us: deck, mesh, command line. The message names file, line, key or entity.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The solution went wrong: NaN, energy blow-up, an unconverged local Newton. The message names step, time, cell.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int exit_input_error = 2;
inline constexpr int exit_numerical_error = 3;
inline constexpr int exit_audit_failure = 5;

}  // namespace meniscus
