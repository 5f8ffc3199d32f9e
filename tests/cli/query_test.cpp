// `mrsc query`, `analyze --property` and `export --exact / --mid-round` as a user runs them: the
// values on the aliasing example (3/7 and 37832/16807 are the model file's and the README's), the
// exit codes of verdicts and of bad properties, and --help.
#include "support/RunMrsc.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include <unistd.h>

using mrsc::test::example;
using mrsc::test::quote;
using mrsc::test::run_mrsc;

TEST_CASE("mrsc --help lists query, and query --help its options and exit codes", "[cli][query]") {
  CHECK_THAT(run_mrsc("--help").out, Catch::Contains("query"));
  auto h = run_mrsc("query --help");
  CHECK(h.code == 0);
  for (const char* o : {"--properties", "--robots", "--solver", "--max-states", "--threads", "--no-lumping", "--json", "Exit codes"})
    CHECK_THAT(h.out, Catch::Contains(o));
  CHECK_THAT(run_mrsc("analyze --help").out, Catch::Contains("--property"));
  auto e = run_mrsc("export --help");
  CHECK_THAT(e.out, Catch::Contains("--exact"));
  CHECK_THAT(e.out, Catch::Contains("--mid-round"));
}

TEST_CASE("query prints each property with its value, exact fractions with --solver rational, and exits 0", "[cli][query]") {
  auto r = run_mrsc("query " + example("aliasing/internal-state.yaml") +
                    " --robots 3 --solver rational 'P=? [ F success ]' 'R{\"rounds\"}=? [ F success | failure ]' 'R=? [ F success ]'");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("P=? [ F success ]"));
  CHECK_THAT(r.out, Catch::Contains("(exactly 3/7)"));
  CHECK_THAT(r.out, Catch::Contains("(exactly 37832/16807)"));
  CHECK_THAT(r.out, Catch::Contains("infinity"));
}

TEST_CASE("a bound that does not hold prints false and exits 1; bounds that hold exit 0", "[cli][query]") {
  const std::string model = example("aliasing/internal-state.yaml") + " --robots 3 --solver rational ";
  auto no = run_mrsc("query " + model + "'P>=0.9 [ F<=200 success ]' 'P=? [ F success ]'");
  CHECK(no.code == 1);
  CHECK_THAT(no.out, Catch::Contains("false"));
  auto yes = run_mrsc("query " + model + "'P<=0.5 [ F success ]' 'P>=3/7 [ F success ]' 'R>1 [ F success | failure ]'");
  CHECK(yes.code == 0);
  CHECK_THAT(yes.out, Catch::Contains("true"));
  CHECK_THAT(yes.out, !Catch::Contains("false"));
}

TEST_CASE("a malformed property exits 2 naming its column, with the text and a caret, and nothing on stdout", "[cli][query]") {
  auto r = run_mrsc("query " + example("aliasing/internal-state.yaml") + " 'P=? [ F success ]' 'P=? [ !S4 U S6 ]'");
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains("<property 2>:1:8: error: 'S4' is not a task state of the model"));
  CHECK_THAT(r.err, Catch::Contains("  P=? [ !S4 U S6 ]\n         ^"));
  CHECK(run_mrsc("query " + example("aliasing/internal-state.yaml")).code == 2);
}

TEST_CASE("query --json is one object with a value per property, exact strings and verdicts", "[cli][query]") {
  auto r = run_mrsc("query " + example("aliasing/internal-state.yaml") +
                    " --robots 3 --solver rational --json 'P=? [ F success ]' 'P<0.5 [ F success ]' 'R=? [ F success ]'");
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"model", "robots", "states", "moments", "solver", "residual", "properties"}) CHECK(j.contains(k));
  REQUIRE(j["properties"].size() == 3);
  CHECK(j["properties"][0]["exact"] == "3/7");
  CHECK(j["properties"][1]["verdict"] == true);
  CHECK(j["properties"][2]["value"].is_null());
  CHECK(j["properties"][2]["infinite"] == true);
}

TEST_CASE("query, analyze --explain and export --mid-round give the same answers on any number of threads", "[cli][query]") {
  // Their chains record the moves of each round, which each thread's kernel numbers as it meets
  // them; at 8 robots (7 137 states) the rounds are shared by the threads.
  const std::string model = example("construction/task1-dact-is-nocomm.yaml") + " --robots 8";
  auto untimed = [](const std::string& out) {
    auto j = nlohmann::json::parse(out);
    for (const char* k : {"build_seconds", "solve_seconds", "check_seconds"}) j.erase(k);
    return j;
  };
  const std::string q = "query " + model + " 'P=? [ F success ]' 'P=? [ F<=40 S3 ]' 'R{\"rounds\"}=? [ F success | failure ]' --json";
  auto q1 = run_mrsc(q + " --threads 1"), q2 = run_mrsc(q + " --threads 2");
  REQUIRE(q1.code == 0);
  REQUIRE(q2.code == 0);
  CHECK(untimed(q1.out) == untimed(q2.out));
  const std::string e = "analyze " + model + " --explain --paths 8 --json";
  auto e1 = run_mrsc(e + " --threads 1"), e2 = run_mrsc(e + " --threads 2");
  REQUIRE(e1.code == 0);
  REQUIRE(e2.code == 0);
  CHECK_THAT(e1.out, Catch::Contains("paths"));
  CHECK(untimed(e1.out) == untimed(e2.out));
  const auto dir = std::filesystem::temp_directory_path() / ("mrsc-query-threads-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* t : {"1", "2"})
    REQUIRE(run_mrsc("export " + model + " --mid-round --threads " + t + " --prism " + quote((dir / t).string())).code == 0);
  for (const char* ext : {".tra", ".lab", ".sta", ".srew"}) {
    INFO(ext);
    const std::string one = mrsc::test::slurp(dir / (std::string("1") + ext));
    CHECK(one.size() > 1000);
    CHECK(one == mrsc::test::slurp(dir / (std::string("2") + ext)));
  }
  std::filesystem::remove_all(dir);
  CHECK(run_mrsc("query " + model + " 'P=? [ F success ]' --threads -1").code == 2);
}

TEST_CASE("a properties file is read line by line, its errors at file:line:column", "[cli][query]") {
  auto path = std::filesystem::temp_directory_path() / "mrsc-query-cli.props";
  {
    std::ofstream f(path);
    f << "// checked by analyze too\nP=? [ F S1 ]\nP=? [ F S9 ]\n";
  }
  auto r = run_mrsc("query " + example("aliasing/stateless.yaml") + " --properties " + quote(path.string()));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains(path.string() + ":3:9: error: 'S9' is not a task state"));
  {
    std::ofstream f(path);
    f << "// checked by analyze too\nP=? [ F S1 ]\n";
  }
  auto ok = run_mrsc("query " + example("aliasing/stateless.yaml") + " --robots 2 --solver rational --properties " + quote(path.string()));
  CHECK(ok.code == 0);
  CHECK_THAT(ok.out, Catch::Contains("(exactly 1/2)"));  // docs/semantics.md's worked example: S1 is passed mid-round
  std::filesystem::remove(path);
}

TEST_CASE("analyze --property adds the properties' results to the analysis, and their verdicts to the exit code", "[cli][query]") {
  const std::string model = example("aliasing/internal-state.yaml") + " --robots 3 --solver rational";
  auto r = run_mrsc("analyze " + model + " --property 'P=? [ F S1 ]' --property 'P>0.5 [ F success ]'");
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("P(success)"));
  CHECK_THAT(r.out, Catch::Contains("P=? [ F S1 ]"));
  CHECK_THAT(r.out, Catch::Contains("false"));
  auto j = run_mrsc("analyze " + model + " --json --property 'P=? [ F success ]'");
  REQUIRE(j.code == 0);
  auto o = nlohmann::json::parse(j.out);
  CHECK(o["properties"][0]["exact"] == o["p_success_exact"]);
  CHECK(run_mrsc("analyze " + model + " --property 'P=? [ F ]'").code == 2);
}

TEST_CASE("export --exact writes fractions and --mid-round a label per task state, the rounds reward and L", "[cli][query]") {
  auto dir = std::filesystem::temp_directory_path() / "mrsc-query-export";
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / "x").string();
  auto r = run_mrsc("export " + example("aliasing/stateless.yaml") + " --robots 2 --exact --mid-round --prism " + quote(prefix));
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("one round is 2 steps"));
  CHECK_THAT(r.out, Catch::Contains("-exact"));
  std::ifstream lab(prefix + ".lab"), srew(prefix + ".srew"), tra(prefix + ".tra");
  std::string header, line, all;
  std::getline(lab, header);
  CHECK(header == "0=\"init\" 1=\"success\" 2=\"failure\" 3=\"stuck\" 4=\"S0\" 5=\"S1\" 6=\"S2\"");
  std::getline(srew, line);
  CHECK(line == "# Reward structure \"rounds\"");
  while (std::getline(tra, line)) all += line + "\n";
  CHECK_THAT(all, Catch::Contains("/"));  // 1/4, 1/2, ...
  CHECK(run_mrsc("export " + example("aliasing/stateless.yaml") + " --exact").code == 2);  // nothing to export
  std::filesystem::remove_all(dir);
}

TEST_CASE("sent(c) is answered exactly, refused at its column for an unknown message, and exported as a PRISM label", "[cli][query][sent]") {
  const std::string model = example("aliasing/communication.yaml") + " --robots 3 --solver rational ";
  auto r = run_mrsc("query " + model + "'P=? [ F (sent(c0) & S1) ]' 'P=? [ !sent(c0) U S2 ]' --json");
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["properties"][0]["exact"] == "3/49");  // property_check_test.cpp derives both by hand
  CHECK(j["properties"][1]["exact"] == "18/49");
  auto bad = run_mrsc("query " + model + "'P=? [ F sent(c7) ]'");
  CHECK(bad.code == 2);
  CHECK(bad.out.empty());
  CHECK_THAT(bad.err, Catch::Contains("<property 1>:1:9: error: 'c7' in sent(c7) is not a message of the controller (its messages: c0)"));

  auto dir = std::filesystem::temp_directory_path() / "mrsc-query-sent";
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / "x").string();
  auto e = run_mrsc("export " + example("aliasing/communication.yaml") + " --robots 3 --mid-round --sent c0 --prism " + quote(prefix));
  REQUIRE(e.code == 0);
  std::ifstream lab(prefix + ".lab"), sta(prefix + ".sta");
  std::string header;
  std::getline(lab, header);
  CHECK(header == "0=\"init\" 1=\"success\" 2=\"failure\" 3=\"stuck\" 4=\"S0\" 5=\"S1\" 6=\"S2\" 7=\"sent_c0\"");
  std::getline(sta, header);
  CHECK(header == "(task,end,stuck,n_m0,sent_c0)");
  auto no_mid = run_mrsc("export " + example("aliasing/communication.yaml") + " --sent c0 --prism " + quote(prefix));
  CHECK(no_mid.code == 2);
  CHECK_THAT(no_mid.err, Catch::Contains("--sent labels the moments of the moment chain: give --mid-round too"));
  auto unknown = run_mrsc("export " + example("aliasing/communication.yaml") + " --mid-round --sent c9 --prism " + quote(prefix));
  CHECK(unknown.code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("--sent c9: not a message of the controller (its messages: c0)"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("export --prism writes every row with a self-loop so that it sums to exactly 1 in file order when a double can", "[cli][export]") {
  auto dir = std::filesystem::temp_directory_path() / "mrsc-export-rowsum";
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / "x").string();
  auto in_order = [](const std::vector<double>& row, std::size_t self, double x) {  // as a reader adds the file
    double sum = 0;
    for (std::size_t k = 0; k < row.size(); ++k) sum += k == self ? x : row[k];
    return sum;
  };
  // The first is the row (0.9999999999999998 before); the second had 1138 such rows of 3255,
  // of which some (58 when this was written) no self-loop can close (a rounding tie to even in an
  // earlier addition makes the partial sums skip every other double, so the sum jumps from 1 - 2^-53
  // to 1 + 2^-52): each of those is proved unclosable below, rather than their number pinned.
  struct Case {
    const char* file;
    const char* options;
  };
  for (const Case& c : {Case{"construction/reproduction/task1-synth-pact-nois-nocomm-gradient.yaml", ""},
                        Case{"construction/reproduction/task2-synth-dact-is-nocomm.yaml", ""},
                        Case{"aliasing/internal-state.yaml", " --robots 6"}}) {
    INFO(c.file);
    REQUIRE(run_mrsc("export " + example(c.file) + c.options + " --prism " + quote(prefix)).code == 0);
    std::ifstream tra(prefix + ".tra");
    long long states = 0, transitions = 0;
    REQUIRE(tra >> states >> transitions);
    std::vector<std::vector<double>> rows(static_cast<std::size_t>(states));  // each row in file order
    std::vector<std::size_t> self(static_cast<std::size_t>(states), SIZE_MAX);
    for (long long k = 0; k < transitions; ++k) {
      long long a = 0, b = 0;
      std::string p;
      REQUIRE(tra >> a >> b >> p);
      auto& row = rows[static_cast<std::size_t>(a)];
      if (a == b) self[static_cast<std::size_t>(a)] = row.size();
      row.push_back(std::strtod(p.c_str(), nullptr));
    }
    int closed = 0, unclosable = 0;
    for (std::size_t a = 0; a < rows.size(); ++a) {
      const std::size_t i = self[a];
      if (i == SIZE_MAX) continue;
      const double x = rows[a][i];
      if (in_order(rows[a], i, x) == 1.0) {
        ++closed;
        continue;
      }
      // Not 1: then no double can be. The sum only grows with the self-loop, so it suffices that it
      // is below 1 64 doubles down, above 1 64 doubles up, and never 1 between.
      INFO("row " << a);
      double lo = x, hi = x;
      for (int k = 0; k < 64; ++k) {
        lo = std::nextafter(lo, 0.0), hi = std::nextafter(hi, 2.0);
        CHECK(in_order(rows[a], i, lo) != 1.0);
        CHECK(in_order(rows[a], i, hi) != 1.0);
      }
      CHECK(in_order(rows[a], i, lo) < 1.0);
      CHECK(in_order(rows[a], i, hi) > 1.0);
      CHECK(std::abs(in_order(rows[a], i, x) - 1.0) <= 0x1p-52);  // the side of the jump nearer 1
      ++unclosable;
    }
    CHECK(closed > 3);
    CHECK(unclosable * 10 < closed);  // ties are the exception
  }
  std::filesystem::remove_all(dir);
}
