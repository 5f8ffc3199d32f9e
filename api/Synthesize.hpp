// The facade's synthesis (mrsc/mrsc.hpp): `mrsc synth MODEL --method M` as a function, the method of
// synth/ followed by the analysis and the design checks of its controller, with the command's --json.
#pragma once

#include "mrsc/api/Facade.hpp"
#include "mrsc/synth/Synthesize.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mrsc {

struct SynthesizeRequest {
  std::optional<long long> robots;  // for the evaluator and the analysis; the file keeps its own
  std::string method;               // as --method names it (JSON "method"); options.method is what runs
  synth::SynthOptions options;      // the command's other options
  std::string command;              // how the file's header names the run ("mrsc synth MODEL --method M ...")
  std::string output;               // -o: where the file goes (JSON "output", the read-back's name); "" for none
  // Called with the file's text once the controller is made, before its analysis (the command writes
  // -o there, so that a later stop keeps the file); null: nothing is written.
  std::function<void(const std::string& text)> write;
  const StopCondition* stop = nullptr;
};

struct SynthesizeReport {
  std::string source, method, output;
  synth::SynthesisResult result;
  std::string file_text;  // the model with the controller, with the decisions as a comment header
  Model checked;          // that file read back, with the run's robots: what is analysed and checked
  std::optional<AnalysisResult> exact;             // the analysis with the exact evaluator
  std::optional<mc::SimulationResult> monte_carlo;  // the analysis with --evaluator mc
  std::vector<Finding> findings;  // the design checks of the controller, sorted by severity
  int errors = 0;
  std::string controller_class;
  // The controller in the notation of Tables 5.1-5.4: Act rules first, then IState, then Comm.
  std::vector<std::string> table() const;
  int exit_code() const { return errors > 0 ? 1 : 0; }  // 1 with an error-level finding
};

SynthesizeReport synthesize(LoadedModel model, const SynthesizeRequest& request);
std::string to_json(const SynthesizeReport& report);  // `mrsc synth --json`, as printed

}  // namespace mrsc
