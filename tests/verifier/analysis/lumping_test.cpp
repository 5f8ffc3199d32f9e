// Lumping internal states (verifier/chain/IStateLumping.hpp) is exact: with and without it every
// probability, reach and expected number of rounds is the same rational number.
#include "mrsc/parse/ModelReader.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace mrsc;

namespace {

AnalysisResult exact(const Model& m, bool lump) {
  AnalysisOptions o;
  o.solver.kind = solver::SolverKind::Rational;
  o.build.lump = lump;
  o.horizon = 5;
  return analyze(m, o);
}

void require_same(const AnalysisResult& a, const AnalysisResult& b) {
  CHECK(*a.p_success.exact == *b.p_success.exact);
  CHECK(*a.p_failure.exact == *b.p_failure.exact);
  CHECK(*a.p_stuck.exact == *b.p_stuck.exact);
  REQUIRE(a.terminal.size() == b.terminal.size());
  for (std::size_t t = 0; t < a.terminal.size(); ++t) CHECK(*a.terminal[t].second.exact == *b.terminal[t].second.exact);
  REQUIRE(a.reach.size() == b.reach.size());
  for (std::size_t s = 0; s < a.reach.size(); ++s) CHECK(*a.reach[s].exact == *b.reach[s].exact);
  REQUIRE(a.expected_rounds.has_value() == b.expected_rounds.has_value());
  if (a.expected_rounds) CHECK(*a.expected_rounds->exact == *b.expected_rounds->exact);
  REQUIRE(a.expected_rounds_success.has_value() == b.expected_rounds_success.has_value());
  if (a.expected_rounds_success) CHECK(*a.expected_rounds_success->exact == *b.expected_rounds_success->exact);
  // The horizon is iterated in doubles for every solver (Analysis.cpp): equal up to summation order.
  CHECK(a.horizon->p_success.value == Approx(b.horizon->p_success.value).margin(1e-14));
  CHECK(a.horizon->p_failure.value == Approx(b.horizon->p_failure.value).margin(1e-14));
}

// A K-stage task where a robot remembers the last landmark it saw (K + 1 internal state values) and
// works only while it remembers the current stage's. Robots that lag behind are all alike from then
// on, so lumped there are at most N + 1 count vectors per stage instead of C(N + k, k).
std::string tracker(int stages, int robots) {
  std::string y = "format: mrsc/1\nrobots: " + std::to_string(robots) + "\nworld:\n  unlisted: stay\n  states:\n";
  auto st = [&](int k) { return k < stages ? "S" + std::to_string(k) : std::string("T"); };
  for (int k = 0; k < stages; ++k) {
    y += "    " + st(k) + ":\n      observe: {\"<L" + std::to_string(k) + ">\": 0.3, \"<work>\": 0.2}\n";
    y += "      act: {\"<a" + std::to_string(k) + ">\": {" + st(k + 1) + ": 0.9, fail: 0.1}}\n";
  }
  y += "task:\n  start: S0\n  terminal: [T]\n  edges: [";
  for (int k = 0; k < stages; ++k) y += std::string(k ? ", " : "") + "[" + st(k) + ", " + st(k + 1) + "]";
  y += "]\ncontroller:\n  istate:\n";
  for (int k = 1; k < stages; ++k) y += "    - \"IState(*, <L" + std::to_string(k) + ">, m" + std::to_string(k) + ")\"\n";
  y += "  act:\n";
  for (int k = 0; k < stages; ++k) y += "    - \"Act(<work>, m" + std::to_string(k) + ", {}, <a" + std::to_string(k) + ">)\"\n";
  return y;
}

}  // namespace

TEST_CASE("lumping internal states changes no exact result on 80 random models, and does merge some", "[analysis][lumping]") {
  int lumped_models = 0;
  for (std::uint64_t seed = 0; seed < 80; ++seed) {
    test::RandomModelOptions ro;
    ro.max_istates = 4;
    Model m = test::random_model(seed, ro);
    INFO("seed " << seed << ", " << m.robots << " robots");
    AnalysisResult a = exact(m, true), b = exact(m, false);
    require_same(a, b);
    CHECK(a.states <= b.states);
    auto chain = build_chain<double>(m, {});
    if (!chain.representative.empty()) ++lumped_models;
  }
  // Without this the property above would hold vacuously.
  CHECK(lumped_models >= 10);
}

TEST_CASE("an 8-value tracker with 32 robots: a few hundred lumped states and P(success) = 0.9^8 exactly", "[analysis][lumping]") {
  Model m = read_model_string(tracker(8, 32), "tracker").model;
  AnalysisOptions o;
  o.solver.kind = solver::SolverKind::Rational;
  AnalysisResult r = analyze(m, o);
  // Each stage is decided by the first robot that applies its action (later ones in S_k+1 do nothing,
  // unlisted: stay), so success is 8 independent 0.9s; reaching each stage has probability 1 otherwise.
  mpq_class nine_tenths(9, 10), expected(1);
  for (int k = 0; k < 8; ++k) expected *= nine_tenths;
  CHECK(*r.p_success.exact == expected);
  // Lumped: in stage k, robots still remembering an older landmark form one class, so there are at
  // most 33 count vectors per stage (unlumped, C(32 + k, k): 15 million at k = 7).
  CHECK(r.states <= 8 * 33);
}

TEST_CASE("the tracker lumped equals the tracker unlumped exactly at small N", "[analysis][lumping]") {
  for (int robots : {1, 2, 3, 5}) {
    INFO(robots << " robots");
    Model m = read_model_string(tracker(4, robots), "tracker").model;
    AnalysisResult a = exact(m, true), b = exact(m, false);
    require_same(a, b);
    if (robots >= 3) CHECK(a.states < b.states);
  }
}

TEST_CASE("a lumped chain state names every internal state of its classes", "[analysis][lumping]") {
  Model m = read_model_string(tracker(3, 2), "tracker").model;
  auto chain = build_chain<double>(m, {});
  REQUIRE_FALSE(chain.representative.empty());
  bool named = false;
  for (int i = 0; i < chain.size(); ++i) named = named || describe_state(m, chain, i).find("m0|m1:") != std::string::npos;
  CHECK(named);
  BuildOptions off;
  off.lump = false;
  auto plain = build_chain<double>(m, off);
  CHECK(plain.representative.empty());
  for (int i = 0; i < plain.size(); ++i) CHECK(describe_state(m, plain, i).find('|') == std::string::npos);
}
