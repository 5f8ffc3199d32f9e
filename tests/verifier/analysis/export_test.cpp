// The PRISM export is a valid explicit DTMC whose probability of reaching "success", computed here
// by plain value iteration over the written files, is the analysed P(success).
#include "mrsc/parse/ModelReader.hpp"
#include "support/RandomModel.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Export.hpp"
#include "mrsc/verifier/analysis/SelfLoop.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>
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
  // Summed left to right in file order, a row with a self-loop is exactly 1 (SelfLoop.hpp), or no
  // double in the self-loop's place makes it 1 (a rounding tie earlier in the row): proved here, the
  // sum growing with the self-loop, by 64 doubles either side. A row without one is as the chain has it.
  for (std::size_t a = 0; a < rows.size(); ++a) {
    double s = 0, self = -1;
    bool loop = false;
    for (const auto& e : rows[a]) {
      s += e.second;
      if (e.first == static_cast<int>(a)) loop = true, self = e.second;
    }
    if (!loop) {
      CHECK(s == Approx(1.0).margin(1e-12));
      continue;
    }
    if (s == 1.0) continue;
    auto with = [&](double x) {
      double t = 0;
      for (const auto& e : rows[a]) t += e.first == static_cast<int>(a) ? x : e.second;
      return t;
    };
    INFO("row " << a << " sums to " << s);
    CHECK(std::abs(s - 1.0) <= 0x1p-52);
    double lo = self, hi = self;
    for (int k = 0; k < 64; ++k) {
      lo = std::nextafter(lo, 0.0), hi = std::nextafter(hi, 2.0);
      CHECK(with(lo) != 1.0);
      CHECK(with(hi) != 1.0);
    }
    CHECK(with(lo) < 1.0);
    CHECK(with(hi) > 1.0);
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

TEST_CASE("the export's self-loop makes its row sum to exactly 1 in file order when a double can, a few doubles from 1 - (the others)", "[export]") {
  auto in_order = [](const std::vector<double>& row) {  // the test's own sum, as a reader adds the file
    double s = 0;
    for (double p : row) s += p;
    return s;
  };
  // Row 1 of task1-synth-pact-nois-nocomm-gradient.yaml (the issue's): with 1 - (the others), the
  // chain's order (failure first), it summed to 0.9999999999999998 in file order.
  std::vector<double> row = {0.0, 0.66829584448042578, 0.04054873631316197, 0.00011780163679974964, 2.4933059619890649e-07,
                             0.25688021865600846};
  const double others = row[5] + row[1] + row[2] + row[3] + row[4];
  row[0] = 1.0 - others;
  REQUIRE(row[0] == 0.034157149583007751);
  REQUIRE(in_order(row) == 0.9999999999999998);
  const double plain = row[0];
  row[0] = closing_self_loop(row, 0, others);
  CHECK(in_order(row) == 1.0);
  CHECK(row[0] == 0.034157149583007806);
  CHECK(std::abs(row[0] - plain) <= 4 * 0x1p-53);

  // Random rows, the self-loop anywhere, within a few units of 2^-53 per entry of 1 - (the others):
  // each sums to 1, or no double can make it (checked here by the sum's growth with the self-loop:
  // below 1 64 doubles down, above 1 64 doubles up, never 1 between) and it is off by at most 2^-52.
  std::mt19937_64 gen(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int moved = 0, unclosable = 0;
  const int trials = 3000;
  for (int t = 0; t < trials; ++t) {
    const std::size_t k = 2 + gen() % 6, self = gen() % (k + 1);
    std::vector<double> rest(k);
    double total = 0;
    for (double& p : rest) total += p = u(gen);
    const double mass = 0.05 + 0.9 * u(gen);  // the others' share of the row
    for (double& p : rest) p = p / total * mass;
    std::vector<double> r = rest;
    r.insert(r.begin() + static_cast<std::ptrdiff_t>(self), 0.0);
    double o = 0;
    for (double p : rest) o += p;
    r[self] = 1.0 - o;
    const double x = closing_self_loop(r, self, o);
    INFO("trial " << t);
    CHECK(std::abs(x - r[self]) <= static_cast<double>(k + 1) * 0x1p-53);
    CHECK(row_sum_in_order(r, self, x) == [&] { auto c = r; c[self] = x; return in_order(c); }());
    if (x != r[self]) ++moved;
    r[self] = x;
    if (in_order(r) == 1.0) continue;
    ++unclosable;
    CHECK(std::abs(in_order(r) - 1.0) <= 0x1p-52);
    std::vector<double> lo = r, hi = r;
    for (int d = 0; d < 64; ++d) {
      lo[self] = std::nextafter(lo[self], 0.0), hi[self] = std::nextafter(hi[self], 2.0);
      CHECK(in_order(lo) != 1.0);
      CHECK(in_order(hi) != 1.0);
    }
    CHECK(in_order(lo) < 1.0);
    CHECK(in_order(hi) > 1.0);
  }
  INFO(unclosable << " of " << trials << " random rows cannot sum to exactly 1; " << moved << " were moved");
  CHECK(moved > trials / 20);          // 1 - (the others) alone would have left those rows off (344 here)
  CHECK(unclosable < trials / 10);     // rounding ties make some rows unclosable, few (97 here)

  // Others already at 1 or more: nothing positive closes the row, the chain's own value stays.
  CHECK(closing_self_loop(std::vector<double>{0.25, 1.25}, 0, 1.25) == 0.25);
  // Rationals: the exact 1 - (the others).
  const std::vector<mpq_class> q = {mpq_class(1, 3), mpq_class(1, 6), mpq_class(1, 2)};
  CHECK(closing_self_loop(q, 1, mpq_class(5, 6)) == mpq_class(1, 6));
}
