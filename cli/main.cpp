// The `mrsc` command: dispatches to a subcommand and maps every error to its exit code.
// 0 success, 1 a finding (check error, crosscheck disagreement, property bound that fails), 2 invalid input, 3 could not finish.
#include "Commands.hpp"
#include "model/Errors.hpp"

#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

int main(int argc, char** argv) {
  CLI::App app{"mrsc: check, analyse and synthesise controllers for minimalist multi-robot systems"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mrsc 0.1.0");
  mrsc::cli::Runner run;
  mrsc::cli::register_check(app, run);
  mrsc::cli::register_simulate(app, run);
  mrsc::cli::register_analyze(app, run);
  mrsc::cli::register_crosscheck(app, run);
  mrsc::cli::register_export(app, run);
  mrsc::cli::register_query(app, run);
  mrsc::cli::register_color(app, run);
  mrsc::cli::register_synth(app, run);
  mrsc::cli::register_construction(app, run);
  mrsc::cli::register_curves(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors are invalid input too: exit 2 with CLI11's message.
    app.exit(e);
    return 2;
  }
  try {
    return run ? run() : 0;
  } catch (const mrsc::InputError& e) {
    std::cout.flush();
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const mrsc::LimitError& e) {
    std::cout.flush();
    std::cerr << e.what() << "\n";
    return 3;
  } catch (const mrsc::AnalysisError& e) {
    std::cout.flush();
    std::cerr << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cout.flush();
    std::cerr << "error: out of memory (lower --max-states, --robots or --trials)\n";
    return 3;
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << "internal error: " << e.what() << "\n";
    return 4;
  }
}
