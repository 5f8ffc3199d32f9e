// Probability literals are read exactly (decimals and fractions) and written back exactly.
// The rational solver depends on 0.1 meaning 1/10, not the nearest double.
#include "mrsc/model/Probability.hpp"

#include <catch2/catch.hpp>

using mrsc::Probability;

TEST_CASE("decimal literals are read as exact rationals", "[probability]") {
  CHECK(Probability::parse("0.1")->exact() == mpq_class(1, 10));
  CHECK(Probability::parse("1")->exact() == 1);
  CHECK(Probability::parse(".25")->exact() == mpq_class(1, 4));
  CHECK(Probability::parse("1e-3")->exact() == mpq_class(1, 1000));
  CHECK(Probability::parse("2.5E-1")->exact() == mpq_class(1, 4));
  CHECK(Probability::parse("0.115")->exact() == mpq_class(23, 200));
  CHECK(Probability::parse(" 0.5 ")->exact() == mpq_class(1, 2));
}

TEST_CASE("fraction literals are read exactly", "[probability]") {
  CHECK(Probability::parse("1/6")->exact() == mpq_class(1, 6));
  CHECK(Probability::parse("2/4")->exact() == mpq_class(1, 2));
  CHECK(Probability::parse("1/6")->value() == Approx(1.0 / 6.0));
}

TEST_CASE("malformed literals are refused with a reason", "[probability]") {
  for (const char* bad : {"", "abc", ".nan", "nan", "inf", "1/0", "1/", "/2", "0.5.5", "1e", "1e99999", "0x10", "1 2", "--1", "1/-2"}) {
    std::string why;
    INFO(bad);
    CHECK_FALSE(Probability::parse(bad, &why).has_value());
    CHECK_FALSE(why.empty());
  }
}

TEST_CASE("text() writes a terminating decimal when there is one, else a fraction", "[probability]") {
  CHECK(Probability(mpq_class(1, 10)).text() == "0.1");
  CHECK(Probability(mpq_class(23, 200)).text() == "0.115");
  CHECK(Probability(mpq_class(1)).text() == "1");
  CHECK(Probability(mpq_class(0)).text() == "0");
  CHECK(Probability(mpq_class(1, 6)).text() == "1/6");
  CHECK(Probability(mpq_class(1, 1024)).text() == "0.0009765625");
}

TEST_CASE("text() reads back to the same rational", "[probability]") {
  for (auto q : {mpq_class(1, 3), mpq_class(7, 8), mpq_class(3, 125), mpq_class(999, 1000), mpq_class(1, 7 * 1024)}) {
    Probability p(q);
    CHECK(Probability::parse(p.text())->exact() == q);
  }
}
