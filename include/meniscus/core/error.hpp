// SPDX-License-Identifier: MIT
// Error types and exit codes. Input errors (bad decks, bad meshes) exit with code 2; numerical failures with
// code 3; output that could not be written (disk full, I/O error) with code 4; a run that ends with its energy
// audit outside a limit (solver/energy_audit.hpp) with code 5.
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

/// Writing the results failed during a run: disk full, a quota, an I/O error, the folder removed. The message names
/// the file and the system's reason. The last checkpoint (written to a temporary file and renamed) stays intact.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int exit_input_error = 2;
inline constexpr int exit_numerical_error = 3;
inline constexpr int exit_output_error = 4;
inline constexpr int exit_audit_failure = 5;

}  // namespace meniscus
