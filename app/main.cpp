// relsph: the special-relativistic SPH solver, its exact references and its verification harness.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "exact_command.hpp"
#include "relsph/solver/errors.hpp"
#include "report_command.hpp"
#include "run_command.hpp"
#include "score_command.hpp"
#include "verify_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "relsph: special-relativistic SPH with exact reference solutions and a "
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
    // --help and --version exit 0; every other parse error (a value that does not convert, an
    // unknown flag, a missing argument) is bad input: status 2, as for every subcommand.
    if (app.exit(e) == 0) return 0;
    // CLI11 reports a missing requirement before arguments it did not expect: name those too.
    const std::vector<std::string> extra = app.remaining(true);
    if (!extra.empty() && e.get_name() != "ExtrasError") {
      std::cerr << "relsph: arguments not expected:";
      for (const auto& a : extra) std::cerr << ' ' << a;
      std::cerr << '\n';
    }
    return 2;
  } catch (const relsph::app::UsageError& e) {
    std::cerr << "relsph: " << e.what() << '\n';
    return 2;
  } catch (const relsph::solver::NumericalError& e) {
    std::cerr << "relsph: numerical failure: " << e.what() << '\n';
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr
        << "relsph: out of memory: the run needs more memory than this machine offers; choose a "
           "lower resolution (--particles or initial.particles)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "relsph: error: " << e.what() << '\n';
    return 1;
  }
  return exit_status;
}
