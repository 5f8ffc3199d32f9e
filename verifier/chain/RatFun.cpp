// RatFun's arithmetic on GiNaC (the one file of mrsc that includes it): rational functions kept in
// normal form, the parameters' symbols, exact evaluation and the sympy/PRISM printers.
#include "mrsc/verifier/chain/RatFun.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Expression.hpp"

#include <ginac/ginac.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <sstream>
#include <unordered_map>

namespace mrsc {

struct RatFun::Impl {
  GiNaC::ex e;  // normal(): numerator/denominator, coprime, not a number
};

namespace {

thread_local const RatFunParameters* current = nullptr;
// Per scope: what each expression became (a model has few distinct ones, the kernel asks often).
thread_local std::unordered_map<const void*, RatFun>* expression_cache = nullptr;

// One symbol per parameter name for the whole process, so that functions built in different scopes
// (a test building two chains) mean the same thing by the same name.
const GiNaC::symbol& symbol_named(const std::string& name) {
  static std::mutex lock;
  static std::map<std::string, GiNaC::symbol> symbols;
  std::lock_guard<std::mutex> guard(lock);
  auto it = symbols.find(name);
  if (it == symbols.end()) it = symbols.emplace(name, GiNaC::symbol(name)).first;
  return it->second;
}

GiNaC::numeric to_numeric(const mpq_class& q) {
  if (q.get_num().fits_slong_p() && q.get_den().fits_slong_p())
    return GiNaC::numeric(q.get_num().get_si()) / GiNaC::numeric(q.get_den().get_si());
  return GiNaC::numeric(q.get_str().c_str());
}

mpq_class to_mpq(const GiNaC::numeric& x) {
  if (!x.is_rational()) throw AnalysisError("internal check failed: a rational function has a coefficient that is not rational; please report this");
  std::ostringstream n, d;
  n << x.numer();
  d << x.denom();
  mpq_class q(mpz_class(n.str()), mpz_class(d.str()));
  q.canonicalize();
  return q;
}

GiNaC::ex to_ex(const mpq_class& c, const std::shared_ptr<const RatFun::Impl>& f) {
  return f ? f->e : GiNaC::ex(to_numeric(c));
}

// One term of an expanded polynomial: its rational coefficient and its (symbol, exponent) factors.
struct Term {
  GiNaC::numeric coefficient = 1;
  std::vector<std::pair<std::string, long>> factors;
};

std::vector<Term> terms_of(const GiNaC::ex& polynomial) {
  const GiNaC::ex p = polynomial.expand();
  std::vector<GiNaC::ex> summands;
  if (GiNaC::is_a<GiNaC::add>(p))
    for (std::size_t i = 0; i < p.nops(); ++i) summands.push_back(p.op(i));
  else
    summands.push_back(p);
  auto factor = [](const GiNaC::ex& x, Term& t) {
    if (GiNaC::is_a<GiNaC::numeric>(x)) {
      t.coefficient *= GiNaC::ex_to<GiNaC::numeric>(x);
    } else if (GiNaC::is_a<GiNaC::symbol>(x)) {
      t.factors.emplace_back(GiNaC::ex_to<GiNaC::symbol>(x).get_name(), 1);
    } else if (GiNaC::is_a<GiNaC::power>(x) && GiNaC::is_a<GiNaC::symbol>(x.op(0)) && GiNaC::is_a<GiNaC::numeric>(x.op(1)) &&
               GiNaC::ex_to<GiNaC::numeric>(x.op(1)).is_pos_integer()) {
      t.factors.emplace_back(GiNaC::ex_to<GiNaC::symbol>(x.op(0)).get_name(), GiNaC::ex_to<GiNaC::numeric>(x.op(1)).to_long());
    } else {
      std::ostringstream o;
      o << x;
      throw AnalysisError("internal check failed: '" + o.str() + "' is not a monomial of an expanded polynomial; please report this");
    }
  };
  std::vector<Term> out;
  for (const GiNaC::ex& s : summands) {
    Term t;
    if (GiNaC::is_a<GiNaC::mul>(s))
      for (std::size_t i = 0; i < s.nops(); ++i) factor(s.op(i), t);
    else
      factor(s, t);
    out.push_back(std::move(t));
  }
  return out;
}

std::string numeric_text(const GiNaC::numeric& x) {
  std::ostringstream o;
  o << x;  // "3", "-3" or "-3/7"
  return o.str();
}

// An expanded polynomial as text. sympy: "3/7*x**2 - y + 1"; PRISM: "(3/7)*x*x - y + 1".
std::string polynomial_text(const GiNaC::ex& polynomial, bool prism) {
  const std::vector<Term> terms = terms_of(polynomial);
  std::string out;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const Term& t = terms[i];
    GiNaC::numeric c = t.coefficient;
    const bool negative = c.is_negative();
    if (negative) c = -c;
    if (i == 0) out += negative ? "-" : "";
    else out += negative ? " - " : " + ";
    std::string monomial;
    for (const auto& [name, power] : t.factors) {
      if (prism)
        for (long k = 0; k < power; ++k) monomial += (monomial.empty() ? "" : "*") + name;
      else
        monomial += (monomial.empty() ? "" : "*") + name + (power == 1 ? "" : "**" + std::to_string(power));
    }
    std::string coefficient = numeric_text(c);
    if (prism && !c.is_integer()) coefficient = "(" + coefficient + ")";
    if (monomial.empty()) out += coefficient;
    else if (c == 1) out += monomial;
    else out += coefficient + "*" + monomial;
  }
  return out.empty() ? "0" : out;
}

int total_degree(const GiNaC::ex& polynomial) {
  int best = 0;
  for (const Term& t : terms_of(polynomial)) {
    long d = 0;
    for (const auto& f : t.factors) d += f.second;
    best = std::max(best, static_cast<int>(d));
  }
  return best;
}

std::string text_of(const mpq_class& c, const std::shared_ptr<const RatFun::Impl>& f, bool prism) {
  if (!f) {
    std::string q = c.get_str();
    return prism && c.get_den() != 1 ? "(" + q + ")" : q;
  }
  const GiNaC::ex nd = f->e.numer_denom();
  const std::string n = polynomial_text(nd.op(0), prism), d = polynomial_text(nd.op(1), prism);
  if (d == "1") return n;
  return "(" + n + ")/(" + d + ")";
}

}  // namespace

RatFun::RatFun(std::shared_ptr<const Impl> f) { set(std::move(f)); }

void RatFun::set(std::shared_ptr<const Impl> f) {
  if (GiNaC::is_a<GiNaC::numeric>(f->e)) {
    c_ = to_mpq(GiNaC::ex_to<GiNaC::numeric>(f->e));
    f_.reset();
  } else {
    c_ = 0;
    f_ = std::move(f);
  }
}

RatFun RatFun::symbol(int k) {
  if (!current || k < 0 || static_cast<std::size_t>(k) >= current->free.size())
    throw AnalysisError("internal check failed: RatFun::symbol outside a parametric build; please report this");
  const std::string& name = current->names[static_cast<std::size_t>(current->free[static_cast<std::size_t>(k)])];
  return RatFun(std::make_shared<const Impl>(Impl{symbol_named(name)}));
}

RatFun& RatFun::operator+=(const RatFun& o) {
  if (!f_ && !o.f_) {
    c_ += o.c_;
    return *this;
  }
  if (o.is_zero_function()) return *this;
  if (is_zero_function()) return *this = o;
  set(std::make_shared<const Impl>(Impl{(to_ex(c_, f_) + to_ex(o.c_, o.f_)).normal()}));
  return *this;
}

RatFun& RatFun::operator-=(const RatFun& o) {
  if (!f_ && !o.f_) {
    c_ -= o.c_;
    return *this;
  }
  if (o.is_zero_function()) return *this;
  set(std::make_shared<const Impl>(Impl{(to_ex(c_, f_) - to_ex(o.c_, o.f_)).normal()}));
  return *this;
}

RatFun& RatFun::operator*=(const RatFun& o) {
  if (!f_ && !o.f_) {
    c_ *= o.c_;
    return *this;
  }
  if (is_zero_function() || o.is_zero_function()) return *this = RatFun(0);
  if (!o.f_ && o.c_ == 1) return *this;
  if (!f_ && c_ == 1) return *this = o;
  set(std::make_shared<const Impl>(Impl{(to_ex(c_, f_) * to_ex(o.c_, o.f_)).normal()}));
  return *this;
}

RatFun& RatFun::operator/=(const RatFun& o) {
  if (o.is_zero_function()) throw AnalysisError("internal check failed: division by the zero function in a parametric chain; please report this");
  if (!f_ && !o.f_) {
    c_ /= o.c_;
    return *this;
  }
  if (is_zero_function()) return *this;
  if (!o.f_ && o.c_ == 1) return *this;
  set(std::make_shared<const Impl>(Impl{(to_ex(c_, f_) / to_ex(o.c_, o.f_)).normal()}));
  return *this;
}

bool operator==(const RatFun& a, const RatFun& b) {
  if (!a.f_ && !b.f_) return a.c_ == b.c_;
  if (!a.f_ || !b.f_) return false;  // a normal form that is not a number is no constant
  if (a.f_ == b.f_) return true;
  return (a.f_->e - b.f_->e).normal().is_zero();
}

mpq_class RatFun::evaluate(const RatFunParameters& parameters, const std::vector<mpq_class>& values) const {
  if (!f_) return c_;
  if (values.size() != parameters.free.size())
    throw AnalysisError("internal check failed: RatFun::evaluate given " + std::to_string(values.size()) + " values for " +
                        std::to_string(parameters.free.size()) + " parameters; please report this");
  GiNaC::exmap at;
  for (std::size_t k = 0; k < values.size(); ++k)
    at[symbol_named(parameters.names[static_cast<std::size_t>(parameters.free[k])])] = to_numeric(values[k]);
  const GiNaC::ex nd = f_->e.numer_denom();
  const GiNaC::ex n = nd.op(0).subs(at), d = nd.op(1).subs(at);
  if (!GiNaC::is_a<GiNaC::numeric>(n) || !GiNaC::is_a<GiNaC::numeric>(d))
    throw AnalysisError("internal check failed: a rational function has symbols that are not its parameters; please report this");
  if (d.is_zero()) throw AnalysisError("the rational function's denominator is 0 at this point (it is not defined there)");
  return to_mpq(GiNaC::ex_to<GiNaC::numeric>(n)) / to_mpq(GiNaC::ex_to<GiNaC::numeric>(d));
}

std::string RatFun::sympy() const { return text_of(c_, f_, false); }
std::string RatFun::prism() const { return text_of(c_, f_, true); }
int RatFun::numerator_degree() const { return f_ ? total_degree(f_->e.numer_denom().op(0)) : 0; }
int RatFun::denominator_degree() const { return f_ ? total_degree(f_->e.numer_denom().op(1)) : 0; }

RatFunScope::RatFunScope(const RatFunParameters& parameters) : previous_(current), previous_cache_(expression_cache) {
  current = &parameters;
  expression_cache = new std::unordered_map<const void*, RatFun>();
}

RatFunScope::~RatFunScope() {
  delete expression_cache;
  current = previous_;
  expression_cache = static_cast<std::unordered_map<const void*, RatFun>*>(previous_cache_);
}

double to_double(const RatFun& x) {
  if (x.is_constant()) return x.constant().get_d();
  if (!current) return 0.0;
  std::vector<mpq_class> at;
  for (int i : current->free) at.push_back(current->point[static_cast<std::size_t>(i)]);
  return x.evaluate(*current, at).get_d();
}

RatFun ratfun_of(const Probability& p) {
  const Expression* e = p.expression();
  if (!e || !current || !expression_cache) return RatFun(p.exact());
  auto cached = expression_cache->find(e);
  if (cached != expression_cache->end()) return cached->second;
  // Children come before their parents in nodes(): one pass in index order, each node's GiNaC value.
  const std::vector<Expression::Node>& nodes = e->nodes();
  std::vector<GiNaC::ex> value(nodes.size());
  bool symbolic = false;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Expression::Node& n = nodes[i];
    const auto a = static_cast<std::size_t>(n.a), b = static_cast<std::size_t>(n.b);
    switch (n.kind) {
      case Expression::Kind::Number: value[i] = to_numeric(n.number); break;
      case Expression::Kind::Parameter: {
        const std::size_t k = static_cast<std::size_t>(n.parameter);
        if (std::find(current->free.begin(), current->free.end(), n.parameter) != current->free.end()) {
          value[i] = symbol_named(current->names[k]);
          symbolic = true;
        } else {
          value[i] = to_numeric(current->point[k]);  // not free: its current value
        }
        break;
      }
      case Expression::Kind::Add: value[i] = value[a] + value[b]; break;
      case Expression::Kind::Sub: value[i] = value[a] - value[b]; break;
      case Expression::Kind::Mul: value[i] = value[a] * value[b]; break;
      case Expression::Kind::Div: value[i] = value[a] / value[b]; break;
      case Expression::Kind::Neg: value[i] = -value[a]; break;
    }
  }
  RatFun r = RatFun(p.exact());
  if (symbolic) r = RatFun(std::make_shared<const RatFun::Impl>(RatFun::Impl{value[static_cast<std::size_t>(e->root())].normal()}));
  // The function at the current point must be the probability's own value there (the reader's).
  std::vector<mpq_class> at;
  for (int k : current->free) at.push_back(current->point[static_cast<std::size_t>(k)]);
  if (r.evaluate(*current, at) != p.exact())
    throw AnalysisError("internal check failed: the rational function of '" + e->text() + "' is " + r.sympy() + ", which is not " +
                        p.exact().get_str() + " at the current point; please report this");
  expression_cache->emplace(e, r);
  return r;
}

}  // namespace mrsc
