// SPDX-License-Identifier: MIT
// Sub-commands of the `meniscus` CLI. Each add_* function registers one sub-command on the app and, when the
// user picks it, stores what to run in `action`. main() runs the action inside the MPI session and maps
// InputError → exit 2, NumericalError → exit 3.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace meniscus::cli {

using Action = std::function<int()>;

void add_run_commands(CLI::App& app, Action& action);            ///< `run`, `check`   (run_command.cpp)
void add_reference_command(CLI::App& app, Action& action);       ///< `reference`      (reference_command.cpp)
void add_material_point_command(CLI::App& app, Action& action);  ///< `material-point` (material_point_command.cpp)

}  // namespace meniscus::cli
