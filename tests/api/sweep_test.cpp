// `mrsc sweep` and the facade's sweep (api/Sweep.hpp): the grid is exact, every point equals the
// model file rewritten with that value and analysed on its own, the command's outputs agree, and shares
// merged (api/SweepShare.hpp) give the whole sweep.
#include "ApiTestHelpers.hpp"
#include "support/RunMrsc.hpp"

#include <mrsc/mrsc.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using mrsc::test::example;
using mrsc::test::read_text;
using mrsc::test::source;
using mrsc::test::run_mrsc;

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a sweep grid has STEPS+1 exact points, both ends included") {
  const mrsc::SweepGrid g = mrsc::parse_sweep_grid("O(S0, <y>)=0:1/2:3");
  CHECK(g.parameter == "O(S0, <y>)");
  CHECK(g.steps == 3);
  CHECK(g.at(0) == 0);
  CHECK(g.at(1) == mpq_class(1, 6));
  CHECK(g.at(2) == mpq_class(1, 3));
  CHECK(g.at(3) == mpq_class(1, 2));
  CHECK(mrsc::parse_sweep_grid("p=0.1:0.3:2").at(1) == mpq_class(1, 5));  // decimals are exact: 0.2, not 0.2000000000000000111
  for (const char* bad : {"p=0:1", "p=0:1:0", "p=0:1:x", "p=1:0:4", "=0:1:2", "p=a:1:2", "p=0:1:2:3", "p0:1:2", "p=0:1:2e5", "p=0:1:1.5e1",
                          "p=0:1:-3", "p=0:1:1e"})
    CHECK_THROWS_AS(mrsc::parse_sweep_grid(bad), mrsc::InputError);
  // STEPS follows the rule of every integer option (README): 1e3 is 1000; the ends read as model
  // files read numbers, 1e-400 exactly.
  CHECK(mrsc::parse_sweep_grid("p=0:1:1e3").steps == 1000);
  CHECK(mrsc::parse_sweep_grid("p=0:1:1E5").steps == 100000);
  const mrsc::SweepGrid tiny = mrsc::parse_sweep_grid("p=1e-400:1e-399:3");
  mpz_class ten400;
  mpz_ui_pow_ui(ten400.get_mpz_t(), 10, 400);
  const mpq_class e400(mpz_class(1), ten400);
  CHECK(tiny.at(0) == e400);
  CHECK(tiny.at(3) == e400 * 10);
  CHECK(tiny.at(1) == e400 * 4);
}

TEST_CASE("a sweep over values whose decimals are hundreds of digits long equals the model file with them written in") {
  // 1e-400 is a number of the model format; its decimal text has 401 digits, more than a literal may
  // have, so the sweep must set the points exactly, not through their text.
  const std::string path = source("examples/aliasing/internal-state.yaml");
  const std::string text = read_text(path);
  mrsc::SweepRequest r;
  r.grid = mrsc::parse_sweep_grid("O(S0, <y>)=1e-400:1e-399:1");
  r.robots = {2};
  r.solver = "rational";
  const mrsc::SweepReport rep = mrsc::sweep(mrsc::load_model(path), r);
  REQUIRE(rep.points.size() == 2);
  for (const auto& [k, written] : std::vector<std::pair<int, std::string>>{{0, "1e-400"}, {1, "1e-399"}}) {
    const std::string edited = replaced(text, "{\"<y>\": 0.5,", "{\"<y>\": " + written + ",");
    mrsc::AnalyzeRequest a;
    a.robots = 2;
    a.solver = "rational";
    const auto want = mrsc::analyze(mrsc::load_model_text(edited, "edited"), a).result;
    REQUIRE(rep.points[static_cast<std::size_t>(k)].p_success.exact);
    CHECK(*rep.points[static_cast<std::size_t>(k)].p_success.exact == *want.p_success.exact);
  }
  const auto run = run_mrsc("sweep " + example("aliasing/internal-state.yaml") + " --param 'O(S0, <y>)=1e-400:1e-399:1' --robots 2 --json");
  CHECK(run.code == 0);
}

TEST_CASE("each point of a sweep equals the model file rewritten with that value") {
  const std::string path = source("examples/aliasing/internal-state.yaml");
  const std::string text = read_text(path);
  mrsc::SweepRequest r;
  r.grid = mrsc::parse_sweep_grid("O(S0, <y>)=1/10:1/2:4");
  r.robots = {1, 3};
  r.solver = "rational";
  const mrsc::SweepReport rep = mrsc::sweep(mrsc::load_model(path), r);
  REQUIRE(rep.points.size() == 10);
  for (std::size_t k = 0; k < rep.points.size(); ++k) {
    const auto& p = rep.points[k];
    CHECK(p.robots == (k < 5 ? 1 : 3));
    CHECK(p.value == r.grid.at(static_cast<int>(k % 5)));
    // The same model with the value written into the file, read by the reader: an independent path.
    const std::string edited = replaced(text, "{\"<y>\": 0.5,", "{\"<y>\": " + mrsc::exact_text(p.value) + ",");
    mrsc::AnalyzeRequest a;
    a.robots = p.robots;
    a.solver = "rational";
    const auto want = mrsc::analyze(mrsc::load_model_text(edited, "edited"), a).result;
    REQUIRE(p.p_success.exact);
    CHECK(*p.p_success.exact == *want.p_success.exact);
    CHECK(*p.p_failure.exact == *want.p_failure.exact);
  }
  // The value changes the answer (a sweep that printed one number everywhere would fail here).
  CHECK(*rep.points[5].p_success.exact != *rep.points[9].p_success.exact);
}

TEST_CASE("mrsc sweep: CSV, JSON and the picture agree with the facade; bad grids are exit 2") {
  const std::string model = example("aliasing/internal-state.yaml");
  const auto csv = run_mrsc("sweep " + model + " --param 'O(S0, <y>)=0.1:0.5:4' --robots 1,2:3 --csv -");
  REQUIRE(csv.code == 0);
  std::istringstream lines(csv.out);
  std::string line;
  int rows = 0;
  std::getline(lines, line);
  CHECK(line == "robots,\"O(S0, <y>)\",p_success,p_failure,p_stuck,expected_rounds");
  while (std::getline(lines, line)) ++rows;
  CHECK(rows == 15);

  char dir[] = "/tmp/mrsc-sweep-XXXXXX";
  REQUIRE(mkdtemp(dir) != nullptr);
  const std::string svg = std::string(dir) + "/p.svg";
  const auto json = run_mrsc("sweep " + model + " --param 'O(S0, <y>)=0.1:0.5:4' --robots 2,3 --json --svg " + svg);
  REQUIRE(json.code == 0);
  const auto j = nlohmann::json::parse(json.out);
  REQUIRE(j["points"].size() == 10);
  mrsc::SweepRequest r;
  r.grid = mrsc::parse_sweep_grid("O(S0, <y>)=0.1:0.5:4");
  r.robots = {2, 3};
  const auto rep = mrsc::sweep(mrsc::load_model(source("examples/aliasing/internal-state.yaml")), r);
  for (std::size_t k = 0; k < 10; ++k) CHECK(j["points"][k]["p_success"].get<double>() == rep.points[k].p_success.value);
  CHECK(j["files"][0]["path"] == svg);
  const std::string picture = read_text(svg);
  CHECK(picture.find("<svg") != std::string::npos);
  std::size_t polylines = 0;
  for (auto at = picture.find("<polyline"); at != std::string::npos; at = picture.find("<polyline", at + 1)) ++polylines;
  CHECK(polylines == 2);  // one line per number of robots
  std::filesystem::remove_all(dir);

  CHECK(run_mrsc("sweep " + model + " --param 'O(S0, <y>)=0.1:0.5'").code == 2);
  CHECK(run_mrsc("sweep " + model + " --param 'O(S0, <y>)=0.1'").code == 2);  // no grid at all
  const auto unknown = run_mrsc("sweep " + model + " --param 'O(S7, <y>)=0.1:0.5:4'");
  CHECK(unknown.code == 2);
  CHECK(unknown.err.find("S7") != std::string::npos);
  // A value that breaks a distribution (0.6 + 0.5 > 1 observed in S0) is named, not computed.
  CHECK(run_mrsc("sweep " + model + " --param 'O(S0, <y>)=0.1:0.9:4'").code == 2);
  CHECK(run_mrsc("sweep " + model + " --param 'O(S0, <y>)=0.1:0.5:4' --robots 0").code == 2);
}

TEST_CASE("sweep --bounds: each cell's guaranteed range holds the exact values inside it") {
  const std::string path = source("examples/parametric/aliasing-noisy.yaml");
  mrsc::SweepRequest r;
  r.grid = mrsc::parse_sweep_grid("alias=0.1:0.9:4");
  r.robots = {2, 3};
  r.cell_bounds = true;
  r.bound_gap = 1e-3;
  const mrsc::SweepReport rep = mrsc::sweep(mrsc::load_model(path), r);
  REQUIRE(rep.cells.size() == 8);
  // Independent points inside each cell (not the grid's own), analysed on their own.
  for (const auto& c : rep.cells) {
    CHECK(c.low <= c.high);
    for (int k = 0; k <= 4; ++k) {
      const mpq_class x = c.from + (c.to - c.from) * mpq_class(k, 4);
      mrsc::LoadedModel m = mrsc::load_model(path);
      mrsc::set_parameter(m, "alias", mrsc::exact_text(x));
      mrsc::AnalyzeRequest a;
      a.robots = c.robots;
      const double p = mrsc::analyze(std::move(m), a).result.p_success.value;
      CHECK(c.low <= p + 1e-12);
      CHECK(p <= c.high + 1e-12);
    }
  }
  // The command prints the cells and fails cleanly on a name that is not a declared parameter.
  const auto run = run_mrsc("sweep " + example("parametric/aliasing-noisy.yaml") + " --param alias=0.1:0.9:4 --bounds --json");
  REQUIRE(run.code == 0);
  CHECK(nlohmann::json::parse(run.out)["cells"].size() == 4);
  CHECK(run_mrsc("sweep " + example("aliasing/internal-state.yaml") + " --param 'O(S0, <y>)=0.1:0.5:4' --bounds").code == 2);
  CHECK(run_mrsc("sweep " + example("parametric/aliasing-noisy.yaml") + " --param alias=0.1:0.9:4 --bound-gap 1e-3").code == 2);
}

TEST_CASE("mrsc sweep: STEPS takes 1e1, and a parameter given twice is exit 2 naming it") {
  const std::string model = example("parametric/aliasing-noisy.yaml");
  const auto e1 = run_mrsc("sweep " + model + " --param alias=0.1:0.9:1e1 --json");
  REQUIRE(e1.code == 0);
  CHECK(nlohmann::json::parse(e1.out)["points"].size() == 11);
  for (const std::string& twice : {std::string(" --param alias=0.1:0.9:4 --param alias=0.3"), std::string(" --param place=0.6 --param alias=0.1:0.9:4 --param place=0.7"),
                                   std::string(" --param alias=0.3 --param alias=0.1:0.9:4")}) {
    const auto r = run_mrsc("sweep " + model + twice);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("is given twice"));
  }
}

TEST_CASE("a sweep split into shares and put back together is the single sweep, byte for byte") {
  // What mpirun -np K mrsc sweep does, in one process: share k of K computes its jobs, its part travels
  // as text, and the parts are merged; the outputs must equal the sweep done whole.
  struct Case {
    std::string path, grid;
    std::vector<long long> robots;
    bool bounds;
  };
  for (const Case& c : {Case{"examples/aliasing/internal-state.yaml", "O(S0, <y>)=1/10:1/2:4", {1, 2, 3}, false},
                        Case{"examples/parametric/aliasing-noisy.yaml", "alias=0.1:0.9:2", {2}, true}}) {
    INFO(c.path);
    const mrsc::LoadedModel model = mrsc::load_model(source(c.path));
    mrsc::SweepRequest r;
    r.grid = mrsc::parse_sweep_grid(c.grid);
    r.robots = c.robots;
    r.cell_bounds = c.bounds;
    const mrsc::SweepReport whole = mrsc::sweep(model, r);
    for (int count : {1, 2, 4, 16}) {  // 16: more shares than jobs, some empty
      INFO(count << " shares");
      std::vector<std::string> parts;
      std::vector<std::size_t> started;
      std::size_t points = 0;
      for (int k = 0; k < count; ++k) {
        mrsc::SweepRequest s = r;
        s.share = {k, count};
        s.on_job = [&](std::size_t job) { started.push_back(job); };
        const mrsc::SweepReport part = mrsc::sweep(model, s);
        points += part.points.size();
        parts.push_back(mrsc::encode_sweep_part(part));
      }
      CHECK(points == whole.points.size());  // every job done once
      std::sort(started.begin(), started.end());
      for (std::size_t j = 0; j < started.size(); ++j) CHECK(started[j] == j);
      const mrsc::SweepReport merged = mrsc::merge_sweep_parts(whole, r, parts);
      CHECK(mrsc::sweep_json(merged) == mrsc::sweep_json(whole));
      CHECK(mrsc::sweep_csv(merged) == mrsc::sweep_csv(whole));
      CHECK(mrsc::sweep_svg(merged) == mrsc::sweep_svg(whole));
      if (count > 1) {
        // A part missing, or the parts in another order, is caught rather than merged into another grid.
        CHECK_THROWS_AS(mrsc::merge_sweep_parts(whole, r, std::vector<std::string>(parts.begin() + 1, parts.end())), std::logic_error);
        std::vector<std::string> swapped = parts;
        std::swap(swapped[0], swapped[1]);
        CHECK_THROWS_AS(mrsc::merge_sweep_parts(whole, r, swapped), std::logic_error);
      }
    }
  }
}
