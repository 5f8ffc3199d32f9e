// The PRISM exports read back as PRISM reads them: rows that sum to 1, the `stuck` label on the states
// analyze counts as stuck, exact fractions with --exact, and a --mid-round export whose labels and
// L-step rounds give, by plain iteration over the files, the values mrsc query computes.
#include "support/RandomModel.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/Export.hpp"
#include "mrsc/verifier/analysis/PropertyCheck.hpp"
#include "mrsc/verifier/analysis/TransientSystem.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

using namespace mrsc;

namespace {

struct Explicit {
  int n = 0;
  std::vector<std::vector<std::pair<int, std::string>>> rows;  // probabilities as written
  std::map<std::string, std::vector<char>> labels;
};

Explicit read_files(const std::string& prefix) {
  Explicit e;
  std::ifstream tra(prefix + ".tra"), lab(prefix + ".lab");
  REQUIRE(tra);
  REQUIRE(lab);
  long long t = 0;
  tra >> e.n >> t;
  e.rows.resize(static_cast<std::size_t>(e.n));
  for (long long k = 0; k < t; ++k) {
    int a = 0, b = 0;
    std::string p;
    REQUIRE(tra >> a >> b >> p);
    e.rows[static_cast<std::size_t>(a)].emplace_back(b, p);
  }
  std::string header, line;
  std::getline(lab, header);
  std::map<int, std::string> names;
  std::istringstream h(header);
  std::string item;
  while (h >> item) {
    auto eq = item.find('=');
    names[std::stoi(item.substr(0, eq))] = item.substr(eq + 2, item.size() - eq - 3);
  }
  for (const auto& [i, name] : names) e.labels[name].assign(static_cast<std::size_t>(e.n), 0);
  while (std::getline(lab, line)) {
    std::istringstream in(line);
    int state = 0;
    char colon = 0;
    in >> state >> colon;
    int l = 0;
    while (in >> l) e.labels[names.at(l)][static_cast<std::size_t>(state)] = 1;
  }
  return e;
}

// P(F<=steps target) from state 0 by value iteration over the files, as PRISM's explicit engine
// computes a bounded reachability (steps = -1: iterate until nothing changes).
double reach(const Explicit& e, const std::vector<char>& target, long long steps) {
  std::vector<double> x(static_cast<std::size_t>(e.n), 0.0);
  for (int i = 0; i < e.n; ++i) x[static_cast<std::size_t>(i)] = target[static_cast<std::size_t>(i)];
  for (long long it = 0; steps < 0 ? it < 100000 : it < steps; ++it) {
    std::vector<double> y = x;
    for (int i = 0; i < e.n; ++i) {
      if (target[static_cast<std::size_t>(i)]) continue;
      double v = 0;
      for (const auto& [j, p] : e.rows[static_cast<std::size_t>(i)]) v += std::stod(p) * x[static_cast<std::size_t>(j)];
      y[static_cast<std::size_t>(i)] = v;
    }
    if (steps < 0 && y == x) break;
    x = std::move(y);
  }
  return x[0];
}

// One directory per process: ctest runs each test case as a process of its own, side by side, and a
// case removes its directory when it ends (a shared one made the other cases fail now and then).
std::string dir() {
  auto d = std::filesystem::temp_directory_path() / ("mrsc-property-export-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

}  // namespace

TEST_CASE("every row of the round export sums to 1 in doubles and its self-loop is 1 minus the rest", "[export]") {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    INFO("seed " << seed);
    Model m = test::random_model(seed);
    auto chain = build_chain<double>(m, {});
    const std::string prefix = dir() + "/rows" + std::to_string(seed);
    write_prism(m, chain, prefix);
    Explicit e = read_files(prefix);
    for (int i = 0; i < e.n; ++i) {
      double sum = 0, others = 0, self = -1;
      for (const auto& [j, p] : e.rows[static_cast<std::size_t>(i)]) {
        sum += std::stod(p);
        if (j == i) self = std::stod(p);
        else others += std::stod(p);
      }
      CHECK(std::fabs(sum - 1.0) <= 2.3e-16);
      if (self >= 0 && i < chain.size()) CHECK(std::fabs(self - (1.0 - others)) <= 1.2e-16);
    }
  }
}

TEST_CASE("the export's stuck label marks exactly the chain states analyze counts as stuck_states", "[export]") {
  int with_stuck = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    INFO("seed " << seed);
    Model m = test::random_model(seed);
    auto chain = build_chain<double>(m, {});
    const std::string prefix = dir() + "/stuck" + std::to_string(seed);
    write_prism(m, chain, prefix);
    Explicit e = read_files(prefix);
    AnalysisResult r = analyze(m, {});
    int labelled = 0;
    for (char s : e.labels.at("stuck")) labelled += s;
    CHECK(labelled == r.stuck_states);
    with_stuck += r.stuck_states > 0;
    TransientSystem<double> sys = transient_system(chain);
    for (int i = 0; i < chain.size(); ++i) CHECK(e.labels.at("stuck")[static_cast<std::size_t>(i)] == !sys.can_end[static_cast<std::size_t>(i)]);
  }
  CHECK(with_stuck >= 3);
}

TEST_CASE("export --exact writes the rational chain's own fractions, each row summing to exactly 1", "[export]") {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    INFO("seed " << seed);
    Model m = test::random_model(seed);
    auto chain = build_chain<mpq_class>(m, {});
    const std::string prefix = dir() + "/exact" + std::to_string(seed);
    write_prism(m, chain, prefix);
    Explicit e = read_files(prefix);
    for (int i = 0; i < chain.size(); ++i) {
      mpq_class sum = 0;
      std::map<int, mpq_class> row;
      for (const auto& [j, p] : e.rows[static_cast<std::size_t>(i)]) {
        mpq_class q(p);
        q.canonicalize();
        sum += q;
        row[j] = q;
      }
      CHECK(sum == 1);
      for (std::int64_t k = chain.transitions.begin[static_cast<std::size_t>(i)]; k < chain.transitions.begin[static_cast<std::size_t>(i) + 1]; ++k)
        CHECK(row[chain.transitions.index[static_cast<std::size_t>(k)]] == chain.transitions.value[static_cast<std::size_t>(k)]);
      if (chain.to_success[static_cast<std::size_t>(i)] > 0) CHECK(row[chain.size()] == chain.to_success[static_cast<std::size_t>(i)]);
    }
  }
}

TEST_CASE("the --mid-round export read as PRISM reads it gives query's reach and bounded values, L steps a round", "[export][property]") {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    INFO("seed " << seed);
    Model m = test::random_model(seed);
    BuildOptions b;
    b.track_rules = true;
    auto chain = build_chain<double>(m, b);
    MomentChain<double> mc = build_moment_chain(chain);
    const std::string prefix = dir() + "/moments" + std::to_string(seed);
    PrismFiles f = write_prism_moments(m, chain, mc, prefix);
    CHECK(f.steps_per_round == mc.max_depth + 1);
    Explicit e = read_files(prefix);
    for (int i = 0; i < e.n; ++i) {
      double sum = 0;
      for (const auto& [j, p] : e.rows[static_cast<std::size_t>(i)]) sum += std::stod(p);
      CHECK(sum == Approx(1.0).margin(1e-12));
    }
    CHECK(e.labels.at("init")[0] == 1);
    AnalysisResult a = analyze(m, {});
    const std::vector<std::string> names = prism_task_labels(m);
    std::vector<Property> props;
    for (StateId s = 0; s < m.state_count(); ++s) {
      CHECK(reach(e, e.labels.at(names[static_cast<std::size_t>(s)]), -1) == Approx(a.reach[static_cast<std::size_t>(s)].value).margin(1e-9));
      props.push_back(parse_property("P=? [ F<=2 " + m.state_name(s) + " ]", "test"));
      bind_property(props.back(), m);
    }
    props.push_back(parse_property("P=? [ F<=3 success ]", "test"));
    bind_property(props.back(), m);
    QueryResult q = query(m, props, {});
    for (StateId s = 0; s < m.state_count(); ++s)
      CHECK(reach(e, e.labels.at(names[static_cast<std::size_t>(s)]), 2LL * f.steps_per_round) ==
            Approx(q.values[static_cast<std::size_t>(s)].value.value).margin(1e-12));
    CHECK(reach(e, e.labels.at("success"), 3LL * f.steps_per_round) == Approx(q.values.back().value.value).margin(1e-12));
    CHECK(reach(e, e.labels.at("stuck"), -1) == Approx(a.p_stuck.value).margin(1e-9));
  }
  std::filesystem::remove_all(dir());
}

TEST_CASE("task state labels are the state's name when PRISM accepts it as a label, else task_<index>", "[export]") {
  Model m;
  for (const char* s : {"S0", "success", "a.b", "task_2", "_ok"}) m.world.states.intern(s);
  CHECK(prism_task_labels(m) == std::vector<std::string>{"S0", "task_1", "task_2_", "task_2", "_ok"});
}

TEST_CASE("the --mid-round export with --sent labels the moments as query's sent(c), read as PRISM reads it", "[export][property][sent]") {
  int checked = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Model m = test::random_model(seed);
    if (m.controller->messages.size() == 0) continue;
    INFO("seed " << seed);
    BuildOptions b;
    b.track_rules = true;
    b.track_sent = {0};
    auto chain = build_chain<double>(m, b);
    MomentChain<double> mc = build_moment_chain(chain);
    const std::string prefix = dir() + "/sent" + std::to_string(seed);
    PrismFiles f = write_prism_moments(m, chain, mc, prefix);
    Explicit e = read_files(prefix);
    const std::string label = prism_sent_labels(m, {0}, prism_task_labels(m))[0];
    REQUIRE(e.labels.count(label));
    const std::string c = m.controller->messages.name(0);
    std::vector<Property> props;
    for (const std::string& t : {"P=? [ F sent(" + c + ") ]", "P=? [ F<=2 sent(" + c + ") ]"}) {
      props.push_back(parse_property(t, "test"));
      bind_property(props.back(), m);
    }
    QueryResult q = query(m, props, {});
    CHECK(reach(e, e.labels.at(label), -1) == Approx(q.values[0].value.value).margin(1e-9));
    CHECK(reach(e, e.labels.at(label), 2LL * f.steps_per_round) == Approx(q.values[1].value.value).margin(1e-12));
    ++checked;
  }
  CHECK(checked >= 5);
  std::filesystem::remove_all(dir());
}
