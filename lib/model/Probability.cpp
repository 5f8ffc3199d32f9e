// Exact reading and writing of probability literals (decimals and fractions) for the model file.
// Decimals are read digit by digit into a rational so that 0.1 means exactly 1/10.
#include "mrsc/model/Probability.hpp"

#include "mrsc/model/Expression.hpp"

#include <cctype>

namespace mrsc {
namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

std::optional<mpq_class> parse_decimal(std::string_view s, std::string* why) {
  auto fail = [&](const char* msg) -> std::optional<mpq_class> {
    if (why) *why = msg;
    return std::nullopt;
  };
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  std::string digits;
  long frac_digits = 0;
  bool any_digit = false, seen_point = false;
  for (; i < s.size(); ++i) {
    char c = s[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digits.push_back(c);
      any_digit = true;
      if (seen_point) ++frac_digits;
    } else if (c == '.' && !seen_point) {
      seen_point = true;
    } else {
      break;
    }
  }
  if (!any_digit) return fail("expected a number");
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
    std::string_view e = s.substr(i);
    if (!all_digits(e)) return fail("malformed exponent");
    if (e.size() > 4) return fail("exponent out of range");
    exponent = std::stol(std::string(e));
    if (eneg) exponent = -exponent;
    i = s.size();
  }
  if (i != s.size()) return fail("unexpected character in number");
  long shift = exponent - frac_digits;
  if (shift > 400 || shift < -400) return fail("exponent out of range");
  mpz_class num(digits, 10);
  mpz_class pow10;
  mpz_ui_pow_ui(pow10.get_mpz_t(), 10, static_cast<unsigned long>(shift < 0 ? -shift : shift));
  mpq_class q = shift >= 0 ? mpq_class(num * pow10) : mpq_class(num, pow10);
  q.canonicalize();
  if (negative) q = -q;
  return q;
}

}  // namespace

std::optional<Probability> Probability::parse(std::string_view text, std::string* why) {
  // Trim surrounding blanks: YAML already strips them from plain scalars, rule text may not.
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  if (text.empty()) {
    if (why) *why = "expected a number, found nothing";
    return std::nullopt;
  }
  if (text.size() > 200) {
    if (why) *why = "number is too long (more than 200 characters)";
    return std::nullopt;
  }
  auto slash = text.find('/');
  if (slash != std::string_view::npos) {
    std::string_view n = text.substr(0, slash), d = text.substr(slash + 1);
    while (!n.empty() && std::isspace(static_cast<unsigned char>(n.back()))) n.remove_suffix(1);
    while (!d.empty() && std::isspace(static_cast<unsigned char>(d.front()))) d.remove_prefix(1);
    if (!all_digits(n) || !all_digits(d)) {
      if (why) *why = "a fraction must be two non-negative integers, as 1/6";
      return std::nullopt;
    }
    mpz_class den(std::string(d), 10);
    if (den == 0) {
      if (why) *why = "division by zero";
      return std::nullopt;
    }
    mpq_class q(mpz_class(std::string(n), 10), den);
    q.canonicalize();
    return Probability(q);
  }
  auto q = parse_decimal(text, why);
  if (!q) return std::nullopt;
  return Probability(*q);
}

std::string exact_text(const mpq_class& q_in) {
  mpq_class q = q_in;
  q.canonicalize();
  // A rational has a terminating decimal iff its reduced denominator is 2^a 5^b.
  mpz_class den = q.get_den();
  unsigned long twos = 0, fives = 0;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) { den /= 2; ++twos; }
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) { den /= 5; ++fives; }
  if (den != 1 || twos > 60 || fives > 60) return q.get_str();
  unsigned long k = twos > fives ? twos : fives;  // q * 10^k is an integer
  if (k == 0) return q.get_num().get_str();
  mpz_class pow10;
  mpz_ui_pow_ui(pow10.get_mpz_t(), 10, k);
  mpz_class scaled = q.get_num() * pow10 / q.get_den();
  bool negative = scaled < 0;
  if (negative) scaled = -scaled;
  std::string digits = scaled.get_str();
  if (digits.size() <= k) digits.insert(0, k + 1 - digits.size(), '0');
  std::string out = digits.substr(0, digits.size() - k) + "." + digits.substr(digits.size() - k);
  while (!out.empty() && out.back() == '0') out.pop_back();
  if (!out.empty() && out.back() == '.') out.pop_back();
  return negative ? "-" + out : out;
}

std::string Probability::text() const { return exact_text(exact_); }

std::string Probability::source_text() const { return expression_ ? expression_->text() : text(); }

}  // namespace mrsc
