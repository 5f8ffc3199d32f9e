// The facade's export (mrsc/mrsc.hpp): `mrsc export MODEL --prism PREFIX --dot FILE` as a function, the
// compiled chain written as PRISM explicit files and/or Graphviz, with the command's text and --json.
#pragma once

#include "mrsc/api/Facade.hpp"
#include "mrsc/model/Underflow.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mrsc {

struct ExportRequest {
  std::optional<long long> robots;
  std::string prism;               // PREFIX of PREFIX.tra, .lab, .sta (and .srew with mid_round); "" for none
  std::string dot;                 // a Graphviz file; "" for none
  std::uint64_t max_states = 10'000'000;
  // Threads building the chain (BuildOptions::threads; 0 = every hardware thread): the files are the
  // same bytes for any number. The moment chain and --parametric are built on one thread.
  int threads = 1;
  bool no_lumping = false;
  bool exact = false;              // probabilities as fractions (prism -exact)
  bool mid_round = false;          // the moment chain
  std::vector<std::string> sent;   // with mid_round: messages whose sending is labelled
  // --parametric NAME...: PREFIX.pm, a PRISM-language DTMC whose probabilities are rational functions
  // of these parameters (undefined constants), instead of the explicit files.
  std::vector<std::string> parametric;
  // Called once the chain is built, before the files are written (the command ends its hard-stop
  // supervisor there, so that no file is cut short).
  std::function<void()> built;
  const StopCondition* stop = nullptr;
};

struct ExportReport {
  struct File {
    std::string path, kind;
    std::uint64_t bytes = 0;
  };
  std::string source;
  std::vector<std::string> parametric;  // the free parameters of a --parametric export
  int robots = 0;
  std::uint64_t states = 0, transitions = 0;
  bool lumped = false, exact = false, mid_round = false;
  std::vector<File> files;
  // Doubles only (not --exact, not --parametric): some probability fell below the smallest normal
  // double (about 2e-308) while the chain was built, or the model states one (tiny_probability), so
  // the files hold it as 0 or with lost digits (issue 12, item 4); --exact writes it exactly.
  bool underflow = false;
  std::optional<TinyProbability> tiny_probability;
  std::string text;  // what the command prints without --json: the files and the PRISM command to check them
};

// Throws InputError when nothing is asked for or the options do not fit together, as the command does
// (check_export_request, which the command calls before it reads the model).
void check_export_request(const ExportRequest& request);
ExportReport export_model(LoadedModel model, const ExportRequest& request);
std::string to_json(const ExportReport& report);  // `mrsc export --json`, as printed

}  // namespace mrsc
