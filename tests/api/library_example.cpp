// The C++ example of docs/library.md, built and run as a test so that the page stays true: P(success)
// of a model for N = 1..4 robots, exactly, and where the failures of the last one come from.
#include <mrsc/mrsc.hpp>

#include <cstdio>

int main(int argc, char** argv) try {
  const mrsc::LoadedModel model = mrsc::load_model(argc > 1 ? argv[1] : "model.yaml");
  for (int n = 1; n <= 4; ++n) {
    mrsc::AnalyzeRequest request;
    request.robots = n;
    request.solver = "rational";  // exact: result.p_success.exact is a GMP fraction
    const mrsc::AnalyzeReport report = mrsc::analyze(model, request);
    std::printf("N = %d  P(success) = %.6f = %s\n", n, report.result.p_success.value,
                report.result.p_success.exact->get_str().c_str());
  }
  mrsc::AnalyzeRequest request;
  request.explain = true;  // what `mrsc analyze --explain` adds
  const mrsc::AnalyzeReport report = mrsc::analyze(model, request);
  for (const auto& [state, p] : report.explanation->failure_by_state)
    std::printf("fails in %s with %.4f\n", model.model.state_name(state).c_str(), p);
} catch (const mrsc::InputError& e) {  // file:line:column: error: ...
  std::fprintf(stderr, "%s\n", e.what());
  return 2;
}
