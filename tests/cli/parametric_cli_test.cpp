// mrsc analyze --parametric and export --prism --parametric end to end, on a small example with two
// parameters: the printed function, read back and evaluated exactly, equals the analysis at other points.
#include "support/RunMrsc.hpp"

#include "mrsc/model/Expression.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using mrsc::test::run_mrsc;

namespace {

const std::string kModel = std::string(MRSC_SOURCE_DIR) + "/examples/parametric/aliasing-noisy.yaml";  // quoted below

// The sympy text with x**k written as x*...*x, read by mrsc's own expression parser, evaluated exactly.
mpq_class evaluate(std::string text, const std::vector<std::string>& names, const std::vector<mpq_class>& point) {
  const std::regex power("([A-Za-z_][A-Za-z_0-9]*)\\*\\*([0-9]+)");
  std::smatch m;
  while (std::regex_search(text, m, power)) {
    std::string product = m[1];
    for (int k = 1; k < std::stoi(m[2]); ++k) product += "*" + std::string(m[1]);
    text = m.prefix().str() + "(" + product + ")" + m.suffix().str();
  }
  std::string why;
  auto e = mrsc::Expression::parse(text, names, &why);
  REQUIRE(e);
  return e->evaluate(point);
}

}  // namespace

TEST_CASE("analyze --parametric prints P(success) as a function that holds at other points", "[cli][parametric]") {
  auto r = run_mrsc("analyze " + mrsc::test::quote(kModel) + " --parametric alias place --json");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["parametric_parameters"] == nlohmann::json::array({"alias", "place"}));
  CHECK(j["parametric"]["checked_against_rational_solver"] == true);
  const std::string f = j["p_success_function"];
  CHECK(f.find("alias") != std::string::npos);
  CHECK(f.find("place") != std::string::npos);
  for (const auto& [alias, place] : {std::pair{"1/3", "3/4"}, std::pair{"1/5", "2/3"}}) {
    CAPTURE(alias, place, f);
    // At the other point the command checks its own function against the rational solver there.
    auto at = run_mrsc("analyze " + mrsc::test::quote(kModel) + " --param alias=" + alias + " --param place=" + place +
                       " --solver rational --parametric alias --json");
    REQUIRE(at.code == 0);
    const auto k = nlohmann::json::parse(at.out);
    const mpq_class expected(k["parametric"]["p_success_at_point"].get<std::string>());
    CHECK(evaluate(f, {"alias", "place"}, {mpq_class(alias), mpq_class(place)}) == expected);
    CHECK(expected.get_d() == Approx(k["p_success"].get<double>()).epsilon(1e-15));
  }
  auto text = run_mrsc("analyze " + mrsc::test::quote(kModel) + " --parametric place");
  REQUIRE(text.code == 0);
  CHECK(text.out.find("P(success) as a function of place") != std::string::npos);
  CHECK(text.out.find("equal to the rational solver's (checked)") != std::string::npos);
}

TEST_CASE("analyze --parametric refuses an undeclared name and a chain above --max-states", "[cli][parametric]") {
  auto r = run_mrsc("analyze " + mrsc::test::quote(kModel) + " --parametric misread");
  CHECK(r.code == 2);
  CHECK(r.err.find("declares no parameter 'misread' (it declares alias, place)") != std::string::npos);
  auto big = run_mrsc("analyze " + mrsc::test::quote(kModel) + " --robots 1 --parametric alias --max-states 1");
  CHECK(big.code == 3);
  CHECK(big.err.find("--max-states 1") != std::string::npos);
}

TEST_CASE("export --prism --parametric writes a PRISM-language model with undefined constants", "[cli][parametric]") {
  const auto dir = std::filesystem::temp_directory_path() / "mrsc-cli-parametric-test";
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / "p").string();
  auto r = run_mrsc("export " + mrsc::test::quote(kModel) + " --prism " + mrsc::test::quote(prefix) + " --parametric alias place");
  REQUIRE(r.code == 0);
  std::ifstream in(prefix + ".pm");
  std::stringstream s;
  s << in.rdbuf();
  const std::string pm = s.str();
  CHECK(pm.find("dtmc") != std::string::npos);
  CHECK(pm.find("const double alias;") != std::string::npos);
  CHECK(pm.find("const double place;") != std::string::npos);
  CHECK(pm.find("label \"success\"") != std::string::npos);
  CHECK(pm.find("**") == std::string::npos);
  CHECK(run_mrsc("export " + mrsc::test::quote(kModel) + " --parametric alias").code == 2);  // no --prism
}
