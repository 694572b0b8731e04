// relsph: the special-relativistic SPH solver, its exact references and its verification harness.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli_support.hpp"
#include "exact_command.hpp"
#include "relsph/solver/errors.hpp"
#include "report_command.hpp"
#include "run_command.hpp"
#include "score_command.hpp"
#include "verify_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"relsph: special-relativistic SPH with exact reference solutions and a "
               "verification harness"};
  app.require_subcommand(1);
  relsph::app::register_exact_command(app);
  relsph::app::register_run_command(app);
  int exit_status = 0;
  relsph::app::register_verify_command(app, exit_status);
  relsph::app::register_report_command(app, exit_status);
  relsph::app::register_score_command(app, exit_status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const relsph::app::UsageError& e) {
    std::cerr << "relsph: " << e.what() << '\n';
    return 2;
  } catch (const relsph::solver::NumericalError& e) {
    std::cerr << "relsph: numerical failure: " << e.what() << '\n';
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "relsph: error: " << e.what() << '\n';
    return 1;
  }
  return exit_status;
}
