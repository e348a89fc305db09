// SPDX-License-Identifier: MIT
// meniscus — explicit coupled thermo-mechanical FE of solidifying steel. Runs alone or under mpirun.
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/parallel/communicator.hpp"

int main(int argc, char** argv) {
  meniscus::MpiSession mpi(&argc, &argv);
  CLI::App app{"Meniscus: explicit coupled thermo-mechanical FE of solidifying steel"};
  app.require_subcommand(1);
  meniscus::cli::Action action;
  meniscus::cli::add_run_commands(app, action);
  meniscus::cli::add_reference_command(app, action);
  meniscus::cli::add_material_point_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : meniscus::exit_input_error;
  }
  try {
    return action ? action() : 0;
  } catch (const meniscus::InputError& e) {
    std::fprintf(stderr, "meniscus: error: %s\n", e.what());
    return meniscus::exit_input_error;
  } catch (const meniscus::NumericalError& e) {
    std::fprintf(stderr, "meniscus: numerical failure: %s\n", e.what());
    return meniscus::exit_numerical_error;
  } catch (const meniscus::OutputError& e) {
    std::fprintf(stderr, "meniscus: output error: %s\n", e.what());
    return meniscus::exit_output_error;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meniscus: internal error: %s\n", e.what());
    return 1;
  }
}
