// The PRISM export is a valid explicit DTMC whose probability of reaching "success", computed here
// by plain value iteration over the written files, is the analysed P(success).
#include "mrsc/parse/ModelReader.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Export.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace mrsc;

namespace {

// Reads PREFIX.tra and PREFIX.lab and returns P(F "success") from the "init" state.
double prism_like_success(const std::string& prefix) {
  std::ifstream tra(prefix + ".tra"), lab(prefix + ".lab");
  REQUIRE(tra);
  REQUIRE(lab);
  int n = 0;
  long long t = 0;
  tra >> n >> t;
  std::vector<std::vector<std::pair<int, double>>> rows(static_cast<std::size_t>(n));
  for (long long k = 0; k < t; ++k) {
    int a = 0, b = 0;
    double p = 0;
    REQUIRE(tra >> a >> b >> p);
    rows[static_cast<std::size_t>(a)].emplace_back(b, p);
  }
  for (const auto& r : rows) {
    double s = 0;
    for (const auto& e : r) s += e.second;
    CHECK(s == Approx(1.0).margin(1e-12));
  }
  std::string header;
  std::getline(lab, header);
  CHECK(header == "0=\"init\" 1=\"success\" 2=\"failure\" 3=\"stuck\"");
  int init = -1, success = -1;
  std::string line;
  while (std::getline(lab, line)) {
    std::istringstream in(line);
    int state = 0;
    char colon = 0;
    in >> state >> colon;
    int label = 0;
    while (in >> label) {
      if (label == 0) init = state;
      if (label == 1) success = state;
    }
  }
  REQUIRE(init >= 0);
  REQUIRE(success >= 0);
  std::vector<double> x(static_cast<std::size_t>(n), 0.0);
  x[static_cast<std::size_t>(success)] = 1.0;
  for (int it = 0; it < 20000; ++it) {
    for (int i = 0; i < n; ++i) {
      if (i == success) continue;
      double v = 0;
      for (const auto& [j, p] : rows[static_cast<std::size_t>(i)]) v += p * x[static_cast<std::size_t>(j)];
      x[static_cast<std::size_t>(i)] = v;
    }
  }
  return x[static_cast<std::size_t>(init)];
}

}  // namespace

TEST_CASE("the PRISM export's reachability probability is the analysed P(success)", "[export]") {
  auto dir = std::filesystem::temp_directory_path() / "mrsc-export-test";
  std::filesystem::create_directories(dir);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    INFO("seed " << seed);
    Model m = test::random_model(seed);
    auto chain = build_chain<double>(m, {});
    std::string prefix = (dir / ("m" + std::to_string(seed))).string();
    PrismFiles f = write_prism(m, chain, prefix);
    CHECK(f.states == chain.size() + 2);
    AnalysisResult r = analyze(m, {});
    CHECK(prism_like_success(prefix) == Approx(r.p_success.value).margin(1e-9));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the Graphviz export refuses chains that are too large to draw", "[export]") {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/internal-state.yaml").model;
  m.robots = 40;
  auto chain = build_chain<double>(m, {});
  REQUIRE(chain.size() > 10);
  CHECK_THROWS_WITH(write_dot(m, chain, "/tmp/never.dot", 10), Catch::Contains("--dot draws chains of at most 10"));
}
