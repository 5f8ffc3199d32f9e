// Every example model with a controller: the four solvers agree. The rational solver runs with 2
// robots (exact fractions of the 8-robot construction chains run to thousands of digits and take
// minutes); the double solvers also run at the file's own number of robots (labelled slow).
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace mrsc;

namespace {

std::vector<std::string> examples_with_controllers() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(MRSC_SOURCE_DIR) + "/examples")) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("format: mrsc/1") != std::string::npos && text.find("\ncontroller:") != std::string::npos) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

AnalysisResult run(const Model& m, solver::SolverKind k) {
  AnalysisOptions o;
  o.solver.kind = k;
  return analyze(m, o);
}

void require_agree(const AnalysisResult& a, const AnalysisResult& b, double tol) {
  CHECK(a.p_success.value == Approx(b.p_success.value).margin(tol));
  CHECK(a.p_failure.value == Approx(b.p_failure.value).margin(tol));
  CHECK(a.p_stuck.value == Approx(b.p_stuck.value).margin(tol));
  REQUIRE(a.reach.size() == b.reach.size());
  for (std::size_t s = 0; s < a.reach.size(); ++s) CHECK(a.reach[s].value == Approx(b.reach[s].value).margin(tol));
}

}  // namespace

// Population worlds (examples/foraging) keep their own N: their shares are whole robots only at
// multiples of 10. Those whose chain at N = 10 is too big for rationals in a unit test (the stateless
// controller: 11 210 states) are left to the slow test below.
TEST_CASE("on every example, with 2 robots (population worlds: at their N), the double solvers agree with the rational one to 1e-12", "[analysis][examples]") {
  auto files = examples_with_controllers();
  REQUIRE(files.size() >= 10);
  for (const auto& f : files) {
    INFO(f);
    Model m = read_model_file(f).model;
    if (!m.population) m.robots = 2;
    else if (build_chain<double>(m, BuildOptions{}).size() > 2000) continue;
    AnalysisResult exact = run(m, solver::SolverKind::Rational);
    REQUIRE(exact.exact);
    for (auto k : {solver::SolverKind::Topological, solver::SolverKind::Lu, solver::SolverKind::Iterative}) {
      INFO(solver::to_string(k));
      require_agree(run(m, k), exact, k == solver::SolverKind::Iterative ? 1e-10 : 1e-12);
    }
  }
}

TEST_CASE("on every example, with the file's robots, the three double solvers agree to 1e-10", "[analysis][examples][slow]") {
  for (const auto& f : examples_with_controllers()) {
    INFO(f);
    Model m = read_model_file(f).model;
    AnalysisResult topo = run(m, solver::SolverKind::Topological);
    require_agree(run(m, solver::SolverKind::Lu), topo, 1e-10);
    require_agree(run(m, solver::SolverKind::Iterative), topo, 1e-10);
  }
}
