// The property language's parser: the documented forms, exact bounds, names bound to the model, and
// errors at source:line:column with a caret — including input nested too deeply, which must not crash.
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/Property.hpp"

#include "mrsc/model/Errors.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace mrsc;

namespace {

Model aliasing() { return read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/internal-state.yaml").model; }

std::string normal(const std::string& text) { return to_string(parse_property(text, "<property 1>")); }

// The message of the InputError a property raises ("" if it parses and binds).
std::string error_of(const std::string& text) {
  try {
    Property p = parse_property(text, "<property 1>");
    Model m = aliasing();
    bind_property(p, m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("each documented form parses and prints back in normal form", "[property]") {
  CHECK(normal("P=? [ F success ]") == "P=? [ F success ]");
  CHECK(normal("P=?[F\"success\"]") == "P=? [ F success ]");
  CHECK(normal("P=? [ F<=12 S1 ]") == "P=? [ F<=12 S1 ]");
  CHECK(normal("P=? [ !S0 U S2 ]") == "P=? [ !S0 U S2 ]");
  CHECK(normal("P=? [ !S0 U<=3 S2 ]") == "P=? [ !S0 U<=3 S2 ]");
  CHECK(normal("P=? [ G !failure ]") == "P=? [ G !failure ]");
  CHECK(normal("P=? [ G<=4 !failure ]") == "P=? [ G<=4 !failure ]");
  CHECK(normal("P>=0.9 [ F<=200 success ]") == "P>=0.9 [ F<=200 success ]");
  CHECK(normal("P<1/3 [ F stuck ]") == "P<1/3 [ F stuck ]");
  CHECK(normal("R{\"rounds\"}=? [ F success ]") == "R{\"rounds\"}=? [ F success ]");
  CHECK(normal("R=? [ F success | failure ]") == "R{\"rounds\"}=? [ F success | failure ]");
  CHECK(normal("R<=7.5 [ F success ]") == "R{\"rounds\"}<=7.5 [ F success ]");
  CHECK(normal("P=? [ F n(m1) >= 2 ]") == "P=? [ F n(m1) >= 2 ]");
  CHECK(normal("P=? [ F n(\"m1\")!=0 & !S0 ]") == "P=? [ F n(m1) != 0 & !S0 ]");
  CHECK(normal("P=? [ (S0 | S1) U (success & !init) ]") == "P=? [ (S0 | S1) U (success & !init) ]");
  CHECK(normal("P=? [ F S0 => S1 ]") == "P=? [ F S0 => S1 ]");
  CHECK(normal("P=? [ F true ]") == "P=? [ F true ]");
  CHECK(normal("P=? [ F \"a b\" ]") == "P=? [ F \"a b\" ]");
  CHECK(normal("P=? [ F \"F\" ]") == "P=? [ F \"F\" ]");
  CHECK(normal("P=? [ !sent(c0) U sent(\"c 1\") & S1 ]") == "P=? [ !sent(c0) U (sent(\"c 1\") & S1) ]");
  CHECK(normal("P=? [ F sent ]") == "P=? [ F sent ]");  // a task state named sent: a predicate only before '('
}

TEST_CASE("! binds tighter than &, & tighter than |, | tighter than =>", "[property]") {
  Property p = parse_property("P=? [ F !S0 & S1 | S2 => failure ]", "<property 1>");
  const StateFormula& f = p.path.right;
  REQUIRE(f.kind == StateFormula::Kind::Implies);
  REQUIRE(f.args[0].kind == StateFormula::Kind::Or);
  REQUIRE(f.args[0].args[0].kind == StateFormula::Kind::And);
  CHECK(f.args[0].args[0].args[0].kind == StateFormula::Kind::Not);
  CHECK(f.args[1].kind == StateFormula::Kind::Failure);
}

TEST_CASE("a probability bound is read exactly as written, as the model's numbers are", "[property]") {
  CHECK(parse_property("P>=0.9 [ F success ]", "p").bound == mpq_class(9, 10));
  CHECK(parse_property("P>=.25 [ F success ]", "p").bound == mpq_class(1, 4));
  CHECK(parse_property("P>=1e-3 [ F success ]", "p").bound == mpq_class(1, 1000));
  CHECK(parse_property("P>=2.5E-1 [ F success ]", "p").bound == mpq_class(1, 4));
  CHECK(parse_property("P<2/6 [ F success ]", "p").bound == mpq_class(1, 3));
  CHECK(parse_property("P>1 [ F success ]", "p").bound == 1);
}

TEST_CASE("a property outside the grammar is refused at its column, with the text and a caret", "[property]") {
  std::string e = error_of("P=? [ F ]");
  CHECK_THAT(e, Catch::StartsWith("<property 1>:1:9: error: expected a state formula"));
  CHECK_THAT(e, Catch::Contains("found ']'"));
  CHECK_THAT(e, Catch::Contains("\n  P=? [ F ]\n          ^"));
  CHECK_THAT(error_of("P=? [ F success"), Catch::StartsWith("<property 1>:1:16: error: expected ']' to close the path formula, found the end"));
  CHECK_THAT(error_of("Q=? [ F success ]"), Catch::StartsWith("<property 1>:1:1: error: a property starts with P"));
  CHECK_THAT(error_of("P? [ F success ]"), Catch::StartsWith("<property 1>:1:2: error: unexpected character '?'"));
  CHECK_THAT(error_of("P>=1.5 [ F success ]"), Catch::StartsWith("<property 1>:1:4: error: a probability bound must lie in [0, 1]"));
  CHECK_THAT(error_of("P>=0.9.1 [ F success ]"), Catch::StartsWith("<property 1>:1:4: error: '0.9.1' is not a number"));
  CHECK_THAT(error_of("P=0.9 [ F success ]"), Catch::StartsWith("<property 1>:1:2: error: expected '=?'"));
  CHECK_THAT(error_of("P=? [ F<3 success ]"), Catch::StartsWith("<property 1>:1:8: error: only '<=K' bounds a path operator"));
  CHECK_THAT(error_of("P=? [ F<=2.5 success ]"), Catch::StartsWith("<property 1>:1:10: error: expected a number of rounds (a whole number)"));
  CHECK_THAT(error_of("P=? [ F<=100000001 success ]"), Catch::Contains("a number of rounds must be at most 100000000"));
  CHECK_THAT(error_of("P=? [ S0 S1 ]"), Catch::StartsWith("<property 1>:1:10: error: expected F, G or 'left U right'"));
  CHECK_THAT(error_of("P=? [ X S1 ]"), Catch::StartsWith("<property 1>:1:7: error: X (next) is not supported"));
  CHECK_THAT(error_of("P=? [ F G S1 ]"), Catch::StartsWith("<property 1>:1:9: error: expected a state formula, found the operator 'G'"));
  CHECK_THAT(error_of("P=? [ F (S1 ]"), Catch::StartsWith("<property 1>:1:13: error: expected ')' to close the '(' at column 9"));
  CHECK_THAT(error_of("P=? [ F \"S1 ]"), Catch::StartsWith("<property 1>:1:9: error: unterminated name"));
  CHECK_THAT(error_of("P=? [ F n(m1) 2 ]"), Catch::StartsWith("<property 1>:1:15: error: expected a comparison"));
  CHECK_THAT(error_of("P=? [ F success ] x"), Catch::StartsWith("<property 1>:1:19: error: unexpected 'x' after the property's closing ']'"));
  CHECK_THAT(error_of("R{\"time\"}=? [ F success ]"), Catch::StartsWith("<property 1>:1:3: error: the only reward structure is \"rounds\""));
  CHECK_THAT(error_of("R=? [ G success ]"), Catch::StartsWith("<property 1>:1:7: error: R{\"rounds\"} takes an unbounded 'F target'"));
  CHECK_THAT(error_of("R=? [ F<=3 success ]"), Catch::Contains("R{\"rounds\"} takes an unbounded 'F target'"));
  CHECK_THAT(error_of("P=? [ F a => b => c ]"), Catch::Contains("a chain of '=>' is ambiguous"));
  CHECK(error_of("P=? [ F success {S1} ]").empty());  // a condition (property_check_test.cpp)
  CHECK_THAT(error_of("P=? [ G success {S1} ]"), Catch::StartsWith("<property 1>:1:17: error: a condition {psi} follows an unbounded F only"));
  CHECK_THAT(error_of("P=? [ F got(c1) ]"), Catch::StartsWith("<property 1>:1:9: error: 'got(...)' is not a predicate here: the predicates are n(m)"));
  CHECK_THAT(error_of("P=? [ F sent() ]"), Catch::StartsWith("<property 1>:1:14: error: expected a message's name in sent(...)"));
  CHECK_THAT(error_of("P=? [ F sent(c1 ]"), Catch::StartsWith("<property 1>:1:17: error: expected ')' after the message's name"));
  CHECK_THAT(error_of("P=? [ F P>0.5 [ F success ] ]"), Catch::StartsWith("<property 1>:1:9: error: expected a state formula, found the operator 'P'"));
  CHECK_THAT(error_of("S=? [ F success ]"), Catch::StartsWith("<property 1>:1:1: error: a property starts with P"));
  CHECK_THAT(error_of("P=? [ F>=3 success ]"), Catch::StartsWith("<property 1>:1:8: error: only '<=K' bounds a path operator"));
}

TEST_CASE("names are bound to the model's task and internal states, and unknown ones refused at their column", "[property]") {
  CHECK(error_of("P=? [ !S0 U n(m1) >= 1 ]").empty());
  Property p = parse_property("P=? [ !S1 U n(m1) >= 1 ]", "<property 1>");
  Model m = aliasing();
  bind_property(p, m);
  CHECK(p.path.left.args[0].id == *m.world.states.find("S1"));
  CHECK(p.path.right.id == *m.controller->istates.find("m1"));
  CHECK(p.uses_counts());
  CHECK_THAT(error_of("P=? [ F S7 ]"), Catch::StartsWith("<property 1>:1:9: error: 'S7' is not a task state of the model (its task states: S0, S1, S2)"));
  CHECK_THAT(error_of("P=? [ F n(m9) > 0 ]"), Catch::StartsWith("<property 1>:1:9: error: 'm9' in n(m9) is not an internal state"));
  // The internal-state example has no Comm rules and no messages.
  CHECK_THAT(error_of("P=? [ F sent(c0) ]"), Catch::StartsWith("<property 1>:1:9: error: 'c0' in sent(c0) is not a message of the controller (it has no messages)"));
  Model comm = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/communication.yaml").model;
  Property q = parse_property("P=? [ F sent(c0) & !sent(c0) | sent(c0) ]", "<property 1>");
  bind_property(q, comm);
  CHECK(q.messages_sent() == std::vector<MessageId>{*comm.controller->messages.find("c0")});
  CHECK_FALSE(q.uses_counts());
  Property r = parse_property("P=? [ F sent(c9) ]", "<property 1>");
  CHECK_THROWS_WITH(bind_property(r, comm), Catch::StartsWith("<property 1>:1:9: error: 'c9' in sent(c9) is not a message of the controller (its messages: c0)"));
}

TEST_CASE("a task state named like a built-in label is refused where the label is used", "[property]") {
  Model m = aliasing();
  m.world.states.intern("success");
  Property p = parse_property("P=? [ F success ]", "<property 1>");
  CHECK_THROWS_WITH(bind_property(p, m), Catch::Contains("the model also has a task state named success"));
}

TEST_CASE("nesting beyond the limit is an error, not a stack overflow, and long flat formulas parse", "[property]") {
  std::string deep = "P=? [ F " + std::string(40000, '(') + "S1" + std::string(40000, ')') + " ]";
  CHECK_THAT(error_of(deep), Catch::Contains("nests deeper than 64 levels"));
  std::string nots = "P=? [ F " + std::string(90000, '!') + "S1 ]";
  CHECK_THAT(error_of(nots), Catch::Contains("nests deeper than 64 levels"));
  std::string ok = "P=? [ F " + std::string(60, '(') + "S1" + std::string(60, ')') + " ]";
  CHECK(error_of(ok).empty());
  std::string flat = "P=? [ F S0";
  for (int i = 0; i < 8000; ++i) flat += " & S1 | S2";
  flat += " ]";
  CHECK(error_of(flat).empty());
  CHECK_THAT(error_of("P=? [ F " + std::string(200000, 'a') + " ]"), Catch::Contains("at most 100000 are accepted"));
}

TEST_CASE("a properties file skips blank and // lines and names file:line:column in errors", "[property]") {
  auto path = std::filesystem::temp_directory_path() / "mrsc-props-test.props";
  {
    std::ofstream f(path);
    f << "// the headline number\nP=? [ F success ]\n\n  // bounded\nP>=0.5 [ F<=3 success ]\nP=? [ S1 S2 ]\n";
  }
  CHECK_THROWS_WITH(read_properties_file(path.string()), Catch::StartsWith(path.string() + ":6:10: error: expected F, G or 'left U right'"));
  {
    std::ofstream f(path);
    f << "// the headline number\nP=? [ F success ]\n\nP>=0.5 [ F<=3 success ]\r\n";
  }
  auto props = read_properties_file(path.string());
  REQUIRE(props.size() == 2);
  CHECK(props[1].line == 4);
  CHECK(to_string(props[1]) == "P>=0.5 [ F<=3 success ]");
  std::filesystem::remove(path);
}
