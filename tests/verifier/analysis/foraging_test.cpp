// The claims of Section 5.2.3 on examples/foraging, exactly and by Monte Carlo: the internal-state
// controller does the whole task, the stateless one stops after R70 Y30, the communicating one gets
// through the first part and not the rest; the checks report the aliasing of the 2nd and 4th state.
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Crosscheck.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/synth/Synthesize.hpp"
#include "mrsc/verifier/checks/PopulationChecks.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

namespace {

Model example(const char* name) { return read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/foraging/" + name).model; }

double reach(const Model& m, const AnalysisResult& r, const char* state) { return r.reach[static_cast<std::size_t>(*m.world.states.find(state))].value; }

}  // namespace

TEST_CASE("DAct-IS-NoComm carries out the whole task (Section 5.2.3.2)", "[foraging]") {
  const Model m = example("dact-is-nocomm.yaml");
  const AnalysisResult r = analyze(m, AnalysisOptions{});
  CHECK(r.p_success.value > 0.99);
  CHECK(reach(m, r, "S6") == Approx(r.p_success.value).margin(1e-12));
}

TEST_CASE("DAct-NoIS-NoComm carries out the task up to R70 Y30 and no further (Section 5.2.3.1)", "[foraging]") {
  const Model m = example("dact-nois-nocomm.yaml");
  const AnalysisResult r = analyze(m, AnalysisOptions{});
  CHECK(reach(m, r, "S2") > 0.9);
  CHECK(reach(m, r, "S3") < 0.01);
  CHECK(r.p_success.value < 1e-5);
}

TEST_CASE("DAct-NoIS-Comm gets through the first part of the task but never completes it (Section 5.2.3.3)", "[foraging]") {
  const Model m = example("dact-nois-comm.yaml");
  AnalysisOptions o;
  o.solver.kind = solver::SolverKind::Rational;
  const AnalysisResult r = analyze(m, o);
  CHECK(reach(m, r, "S3") > 0.99);
  CHECK(*r.p_success.exact == 0);
}

TEST_CASE("The checks report the 2nd and 4th states as aliased and the stateless rule that suffers from it", "[foraging]") {
  const Model m = example("dact-nois-nocomm.yaml");
  const auto findings = check_population(m);
  const StateId s2 = *m.world.states.find("S2"), s4 = *m.world.states.find("S4");
  bool aliased = false, troublesome = false;
  for (const auto& f : findings) {
    if (f.code == "aliased-targets" && f.states == std::vector<StateId>{s2, s4}) aliased = true;
    if (f.code == "troublesome-aliasing" && f.severity == Severity::Warning &&
        std::find(f.states.begin(), f.states.end(), s4) != f.states.end() &&
        std::find(f.related_states.begin(), f.related_states.end(), s2) != f.related_states.end())
      troublesome = true;
  }
  CHECK(aliased);
  CHECK(troublesome);
  // With internal state the same kind of rule names its stage: a note, not a warning.
  for (const auto& f : check_population(example("dact-is-nocomm.yaml")))
    if (f.code == "troublesome-aliasing") CHECK(f.severity == Severity::Note);
}

TEST_CASE("Exact and Monte Carlo agree on the three foraging controllers at N = 10", "[foraging][crosscheck]") {
  for (const char* name : {"dact-is-nocomm.yaml", "dact-nois-nocomm.yaml", "dact-nois-comm.yaml"}) {
    INFO(name);
    CrosscheckOptions o;
    o.simulation.trials = 2000;
    o.simulation.seed = 11;
    o.simulation.max_rounds = 400;
    o.simulation.threads = 2;
    o.simulation.confidence = 0.999;
    const CrosscheckResult r = crosscheck(example(name), o);
    CHECK(r.agree());
  }
}

TEST_CASE("The synthesis methods refuse a population world with a reason instead of writing rules", "[foraging]") {
  synth::SynthOptions o;
  o.method = synth::Method::DActISNoComm;
  CHECK_THROWS_AS(synth::synthesize(example("task.yaml"), o), InputError);
}
