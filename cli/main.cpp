// The `mrsc` command: dispatches to a subcommand and maps every error to its exit code, in this one
// place: 0 success, 1 a finding, 2 invalid input, 3 could not complete, 130 interrupted, 4 a bug.
#include "Commands.hpp"
#include "Distributed.hpp"
#include "Output.hpp"

#include "mrsc/model/Errors.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <optional>
#include <ostream>
#include <string_view>
#include <system_error>

namespace {

namespace dist = mrsc::cli::dist;

bool g_json = false;  // --json of the chosen subcommand: errors are then a JSON object on stdout
// Several MPI ranks: a failure is kept, agreed on by every rank (dist::agree) and printed by rank 0.
bool g_defer = false;
dist::Failure g_failure;                // this rank's

void print_failure(const std::string& text, const std::string& json) {
  std::cout.flush();
  std::cerr << text << "\n";
  if (!json.empty()) std::cout << json << "\n" << std::flush;
}

// The message on stderr and, with --json, {"error": ...} on stdout; returns the exit code.
int fail(int code, const std::string& text, const std::string& message, const mrsc::SourceLoc* loc = nullptr) {
  const std::string json = g_json ? mrsc::cli::error_json(code, loc, message) : "";
  if (g_defer)
    g_failure = {code, dist::rank(), text, json};
  else
    print_failure(text, json);
  return code;
}

// Every rank ends here: they agree on the first failure of any (rank 0 prints it) or on success.
int finish_ranks(int code) {
  // A failure learnt while running (dist::RankFailure, or a stop of another rank): the ranks that
  // failed have left, so no second agreement.
  std::optional<dist::Failure> f = dist::agreed_failure() ? dist::agreed_failure() : dist::agree(g_failure);
  if (!f) return code;
  if (dist::root()) {
    std::string text = f->text;
    if (f->rank != 0) text += " (on MPI rank " + std::to_string(f->rank) + " of " + std::to_string(dist::size()) + ")";
    print_failure(text, f->json);
  }
  return f->code;
}

// Help and usage errors are the same on every rank: rank 0 alone shows them.
std::ostream& null_stream() {
  static std::ostream null(nullptr);
  return null;
}

// The message without the "error: " every error type puts in front.
std::string bare(const char* what) {
  std::string_view w = what;
  if (w.rfind("error: ", 0) == 0) w.remove_prefix(7);
  return std::string(w);
}

bool json_requested(CLI::App& app, bool parsed, int argc, char** argv) {
  if (parsed) {
    for (CLI::App* sub : app.get_subcommands())
      if (const CLI::Option* o = sub->get_option_no_throw("--json")) return o->count() > 0;
    return false;
  }
  // The command line did not parse: go by the words.
  for (int i = 1; i < argc; ++i)
    if (std::string_view(argv[i]) == "--json") return true;
  return false;
}

int run_command(const mrsc::cli::Runner& run) {
  try {
    int code = run ? run() : 0;
    // A result lost on the way out is no result: a full disk or a closed pipe under stdout.
    std::cout.flush();
    errno = 0;
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
      const std::string why = errno ? std::strerror(errno) : "write error";
      g_json = false;  // stdout is what failed
      return fail(3, "error: cannot write the results to standard output: " + why, why);
    }
    return code;
  } catch (const dist::RankFailure& e) {
    return e.failure().code;  // printed by finish_ranks()
  } catch (const mrsc::InputError& e) {
    return fail(2, e.what(), e.message(), &e.loc());
  } catch (const mrsc::StoppedError& e) {
    return fail(e.why() == mrsc::StoppedError::Why::Signal ? 130 : 3, e.what(), bare(e.what()));
  } catch (const mrsc::LimitError& e) {
    return fail(3, e.what(), bare(e.what()));
  } catch (const mrsc::AnalysisError& e) {
    return fail(3, e.what(), bare(e.what()));
  } catch (const mrsc::ResourceError& e) {
    return fail(3, e.what(), bare(e.what()));
  } catch (const std::bad_alloc&) {
    const std::string m = "out of memory (lower --max-states, --robots, --trials or --threads)";
    return fail(3, "error: " + m, m);
  } catch (const std::system_error& e) {
    // Threads and other system resources the machine refused.
    const std::string m = std::string("the system refused a resource: ") + e.what() + " (lower --threads)";
    return fail(3, "error: " + m, m);
  } catch (const std::exception& e) {
    return fail(4, std::string("internal error: ") + e.what() + " (a bug in mrsc: please report it)", e.what());
  }
}

}  // namespace

int run_main(int argc, char** argv);

int main(int argc, char** argv) {
  try {
    dist::start(argc, argv);
  } catch (const mrsc::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: could not start MPI: " << e.what() << "\n";
    return 3;
  }
  const int code = run_main(argc, argv);
  dist::stop();
  return code;
}

int run_main(int argc, char** argv) {
  CLI::App app{"mrsc: check, analyse and synthesise controllers for minimalist multi-robot systems"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mrsc 0.1.0");
  mrsc::cli::add_exit_codes(&app);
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
  mrsc::cli::register_merge(app, run);
  mrsc::cli::register_sweep(app, run);
  for (CLI::App* sub : app.get_subcommands({})) mrsc::cli::add_exit_codes(sub);
  std::ostream& out = dist::root() ? std::cout : null_stream();
  std::ostream& err = dist::root() ? std::cerr : null_stream();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    // Usage errors are invalid input too: exit 2 with CLI11's message.
    g_json = json_requested(app, false, argc, argv);
    app.exit(e, out, err);
    if (g_json) std::cout << mrsc::cli::error_json(2, nullptr, e.what()) << "\n";
    return 2;
  } catch (const mrsc::InputError& e) {
    // An option value checked while parsing (the integer options).
    g_json = json_requested(app, false, argc, argv);
    if (!dist::root()) return 2;
    return fail(2, e.what(), e.message(), &e.loc());
  }
  g_json = json_requested(app, true, argc, argv);
  if (dist::size() == 1) return run_command(run);
  // Several MPI ranks: the commands that share their work, and the rest refused (on every rank alike).
  g_defer = true;
  const std::string command = app.get_subcommands().front()->get_name();
  if (command != "simulate" && command != "crosscheck" && command != "synth" && command != "sweep")
    run = [command] {
      dist::require_single_process(command);
      return 0;
    };
  return finish_ranks(run_command(run));
}
