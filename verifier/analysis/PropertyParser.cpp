// A small hand-written recursive-descent parser for the property language (Property.hpp): a lexer,
// one function per grammar rule, errors at source:line:column with the text and a caret.
#include "mrsc/verifier/analysis/Property.hpp"

#include "mrsc/model/Errors.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace mrsc {
namespace {

struct Token {
  enum class Kind { End, Ident, String, Number, LBracket, RBracket, LBrace, RBrace, LParen, RParen, Not, And, Or, Implies,
                    Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual, Query };
  Kind kind = Kind::End;
  std::string text;  // as written (a String without its quotes and escapes)
  int column = 0;    // 1-based
};

// The error every rule throws: where, what, and the text with a caret under the column.
[[noreturn]] void fail(const Property& p, int column, const std::string& message) {
  std::string caret(static_cast<std::size_t>(std::max(column, 1) - 1), ' ');
  throw InputError(SourceLoc{p.source, p.line, column}, message + "\n  " + p.text + "\n  " + caret + "^");
}

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-'; }

std::vector<Token> lex(const Property& p) {
  const std::string& s = p.text;
  std::vector<Token> out;
  std::size_t i = 0;
  auto add = [&](Token::Kind k, std::size_t len) {
    out.push_back(Token{k, s.substr(i, len), static_cast<int>(i) + 1});
    i += len;
  };
  while (i < s.size()) {
    const char c = s[i];
    const char d = i + 1 < s.size() ? s[i + 1] : '\0';
    if (c == ' ' || c == '\t') {
      ++i;
    } else if (ident_start(c)) {
      std::size_t j = i;
      while (j < s.size() && ident_char(s[j])) ++j;
      add(Token::Kind::Ident, j - i);
    } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && std::isdigit(static_cast<unsigned char>(d)))) {
      // A decimal (0.9, .5, 1e-3) or a fraction of whole numbers (9/10); checked when it is used.
      std::size_t j = i;
      while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.' || s[j] == '/')) ++j;
      if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
        ++j;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      }
      add(Token::Kind::Number, j - i);
    } else if (c == '"') {
      Token t{Token::Kind::String, "", static_cast<int>(i) + 1};
      std::size_t j = i + 1;
      for (; j < s.size() && s[j] != '"'; ++j) {
        if (s[j] == '\\' && j + 1 < s.size()) ++j;  // \" and \\ inside a name
        t.text.push_back(s[j]);
      }
      if (j >= s.size()) fail(p, t.column, "unterminated name: a '\"' opened here is never closed");
      if (t.text.empty()) fail(p, t.column, "an empty name \"\"");
      out.push_back(t);
      i = j + 1;
    } else if (c == '<' && d == '=') add(Token::Kind::LessEqual, 2);
    else if (c == '>' && d == '=') add(Token::Kind::GreaterEqual, 2);
    else if (c == '!' && d == '=') add(Token::Kind::NotEqual, 2);
    else if (c == '=' && d == '?') add(Token::Kind::Query, 2);
    else if (c == '=' && d == '>') add(Token::Kind::Implies, 2);
    else if (c == '<') add(Token::Kind::Less, 1);
    else if (c == '>') add(Token::Kind::Greater, 1);
    else if (c == '=') add(Token::Kind::Equal, 1);
    else if (c == '!') add(Token::Kind::Not, 1);
    else if (c == '&') add(Token::Kind::And, 1);
    else if (c == '|') add(Token::Kind::Or, 1);
    else if (c == '[') add(Token::Kind::LBracket, 1);
    else if (c == ']') add(Token::Kind::RBracket, 1);
    else if (c == '{') add(Token::Kind::LBrace, 1);
    else if (c == '}') add(Token::Kind::RBrace, 1);
    else if (c == '(') add(Token::Kind::LParen, 1);
    else if (c == ')') add(Token::Kind::RParen, 1);
    else {
      std::string shown = std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c) : "a non-printing byte";
      fail(p, static_cast<int>(i) + 1, "unexpected character '" + shown + "' (names with such characters go in double quotes)");
    }
  }
  out.push_back(Token{Token::Kind::End, "", static_cast<int>(s.size()) + 1});
  return out;
}

// Bare words with a meaning of their own; a task state of that name is written in quotes.
bool is_operator_word(const std::string& w) { return w == "P" || w == "R" || w == "F" || w == "G" || w == "U" || w == "X"; }

std::optional<Comparison> comparison(Token::Kind k) {
  switch (k) {
    case Token::Kind::Less: return Comparison::Less;
    case Token::Kind::LessEqual: return Comparison::LessEqual;
    case Token::Kind::Greater: return Comparison::Greater;
    case Token::Kind::GreaterEqual: return Comparison::GreaterEqual;
    case Token::Kind::Equal: return Comparison::Equal;
    case Token::Kind::NotEqual: return Comparison::NotEqual;
    default: return std::nullopt;
  }
}

std::string describe(const Token& t) {
  if (t.kind == Token::Kind::End) return "the end of the property";
  if (t.kind == Token::Kind::String) return "\"" + t.text + "\"";
  return "'" + t.text + "'";
}

class Parser {
public:
  explicit Parser(Property& p) : p_(p), tokens_(lex(p)) {}

  // property := ('P' | 'R' ['{' STRING '}']) bound '[' path [ '{' state '}' ] ']'
  void property() {
    const Token& op = peek();
    if (op.kind != Token::Kind::Ident || (op.text != "P" && op.text != "R"))
      fail(p_, op.column, "a property starts with P (a probability) or R (expected rounds), found " + describe(op));
    next();
    if (op.text == "R") {
      p_.op = Property::Operator::Rounds;
      if (peek().kind == Token::Kind::LBrace) {
        next();
        const Token& name = next();
        if (name.kind != Token::Kind::String || name.text != "rounds")
          fail(p_, name.column, "the only reward structure is \"rounds\" (one per round started), found " + describe(name));
        expect(Token::Kind::RBrace, "'}' after the reward structure's name");
      }
    }
    bound();
    expect(Token::Kind::LBracket, "'[' before the path formula");
    path();
    if (peek().kind == Token::Kind::LBrace) {
      const int column = peek().column;
      if (p_.op != Property::Operator::Probability || p_.path.kind != PathFormula::Kind::Finally || p_.path.rounds)
        fail(p_, column, "a condition {psi} follows an unbounded F only: P=? [ F phi {psi} ], the probability of F phi given F psi");
      next();
      p_.condition = state(0);
      expect(Token::Kind::RBrace, "'}' to close the condition");
    }
    expect(Token::Kind::RBracket, "']' to close the path formula");
    if (peek().kind != Token::Kind::End) fail(p_, peek().column, "unexpected " + describe(peek()) + " after the property's closing ']'");
  }

private:
  const Token& peek(std::size_t ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  void expect(Token::Kind k, const std::string& what) {
    if (peek().kind != k) fail(p_, peek().column, "expected " + what + ", found " + describe(peek()));
    next();
  }
  bool at_word(const char* w) const { return peek().kind == Token::Kind::Ident && peek().text == w; }

  // bound := '=?' | cmp NUMBER, with cmp one of < <= > >=
  void bound() {
    const Token& t = next();
    if (t.kind == Token::Kind::Query) return;
    auto c = comparison(t.kind);
    if (!c || *c == Comparison::Equal || *c == Comparison::NotEqual)
      fail(p_, t.column, "expected '=?' (a query) or a bound such as '>=0.9' after the operator, found " + describe(t));
    const Token& b = next();
    if (b.kind != Token::Kind::Number) fail(p_, b.column, "expected a number after " + describe(t) + ", found " + describe(b));
    p_.cmp = c;
    p_.bound = number(b);
    p_.bound_text = b.text;
    if (p_.op == Property::Operator::Probability && p_.bound > 1)
      fail(p_, b.column, "a probability bound must lie in [0, 1], got " + b.text);
  }

  // An exact rational from a decimal (0.9 is 9/10) or a fraction of whole numbers.
  mpq_class number(const Token& t) {
    const std::string& s = t.text;
    auto bad = [&] { fail(p_, t.column, "'" + s + "' is not a number (write a decimal such as 0.9 or 1e-3, or a fraction such as 9/10)"); };
    std::size_t slash = s.find('/');
    if (slash != std::string::npos) {
      std::string a = s.substr(0, slash), b = s.substr(slash + 1);
      auto digits = [](const std::string& x) { return !x.empty() && x.size() < 400 && x.find_first_not_of("0123456789") == std::string::npos; };
      if (!digits(a) || !digits(b)) bad();
      const mpz_class num(a, 10), den(b, 10);
      if (den == 0) fail(p_, t.column, "a fraction with denominator 0");
      mpq_class q(num, den);
      q.canonicalize();
      return q;
    }
    std::size_t e = s.find_first_of("eE");
    std::string mant = s.substr(0, e);
    long exponent = 0;
    if (e != std::string::npos) {
      std::string ex = s.substr(e + 1);
      if (ex.empty() || ex == "+" || ex == "-" || ex.size() > 6) bad();
      exponent = std::stol(ex);
    }
    std::size_t dot = mant.find('.');
    if (dot != std::string::npos && mant.find('.', dot + 1) != std::string::npos) bad();
    std::string digits = mant;
    if (dot != std::string::npos) {
      exponent -= static_cast<long>(mant.size() - dot - 1);
      digits.erase(dot, 1);
    }
    if (digits.empty() || digits.size() > 400 || digits.find_first_not_of("0123456789") != std::string::npos) bad();
    if (exponent > 400 || exponent < -400) bad();
    mpz_class ten_pow;
    mpz_ui_pow_ui(ten_pow.get_mpz_t(), 10, static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
    const mpz_class whole(digits, 10);
    mpq_class q = exponent < 0 ? mpq_class(whole, ten_pow) : mpq_class(whole * ten_pow);
    q.canonicalize();
    return q;
  }

  // A whole number for a round bound or a count.
  long long whole(const Token& t, long long max, const std::string& what) {
    if (t.kind != Token::Kind::Number || t.text.find_first_not_of("0123456789") != std::string::npos)
      fail(p_, t.column, "expected " + what + " (a whole number), found " + describe(t));
    if (t.text.size() > 12 || std::stoll(t.text) > max)
      fail(p_, t.column, what + " must be at most " + std::to_string(max) + ", got " + t.text);
    return std::stoll(t.text);
  }

  std::optional<long long> rounds_bound() {
    if (peek().kind != Token::Kind::LessEqual) {
      if (comparison(peek().kind))
        fail(p_, peek().column, "only '<=K' bounds a path operator (K rounds), found " + describe(peek()));
      return std::nullopt;
    }
    next();
    return whole(next(), kMaxPropertyRounds, "a number of rounds");
  }

  // path := 'F' ['<=' K] state | 'G' ['<=' K] state | state 'U' ['<=' K] state
  void path() {
    PathFormula& f = p_.path;
    const int column = peek().column;
    if (at_word("F") || at_word("G")) {
      const Token& op = next();
      f.kind = op.text == "F" ? PathFormula::Kind::Finally : PathFormula::Kind::Globally;
      f.rounds = rounds_bound();
      f.right = state(0);
    } else if (at_word("X")) {
      fail(p_, peek().column, "X (next) is not supported: a step of the expanded chain is not a round (use F<=1)");
    } else {
      f.left = state(0);
      if (!at_word("U")) fail(p_, peek().column, "expected F, G or 'left U right' in the path formula, found " + describe(peek()));
      next();
      f.kind = PathFormula::Kind::Until;
      f.rounds = rounds_bound();
      f.right = state(0);
    }
    if (p_.op == Property::Operator::Rounds && (f.kind != PathFormula::Kind::Finally || f.rounds))
      fail(p_, column, "R{\"rounds\"} takes an unbounded 'F target' (the expected rounds until target holds)");
  }

  void deeper(int depth, int column) {
    if (depth >= kMaxPropertyNesting)
      fail(p_, column, "the formula nests deeper than " + std::to_string(kMaxPropertyNesting) + " levels of parentheses and '!'");
  }

  // state := or ('=>' or)?        (=> binds loosest, as in PRISM; a chain of them is refused)
  StateFormula state(int depth) {
    deeper(depth, peek().column);
    StateFormula a = disjunction(depth);
    if (peek().kind != Token::Kind::Implies) return a;
    next();
    StateFormula b = disjunction(depth);
    if (peek().kind == Token::Kind::Implies) fail(p_, peek().column, "a chain of '=>' is ambiguous: add parentheses");
    StateFormula f;
    f.kind = StateFormula::Kind::Implies;
    f.column = a.column;
    f.args.push_back(std::move(a));
    f.args.push_back(std::move(b));
    return f;
  }

  StateFormula nary(StateFormula::Kind kind, Token::Kind op, int depth, StateFormula (Parser::*operand)(int)) {
    StateFormula first = (this->*operand)(depth);
    if (peek().kind != op) return first;
    StateFormula f;
    f.kind = kind;
    f.column = first.column;
    f.args.push_back(std::move(first));
    while (peek().kind == op) {
      next();
      f.args.push_back((this->*operand)(depth));
    }
    return f;
  }
  StateFormula disjunction(int depth) { return nary(StateFormula::Kind::Or, Token::Kind::Or, depth, &Parser::conjunction); }
  StateFormula conjunction(int depth) { return nary(StateFormula::Kind::And, Token::Kind::And, depth, &Parser::negation); }

  // negation := '!' negation | atom
  StateFormula negation(int depth) {
    if (peek().kind != Token::Kind::Not) return atom(depth);
    const Token& t = next();
    deeper(depth + 1, t.column);
    StateFormula f;
    f.kind = StateFormula::Kind::Not;
    f.column = t.column;
    f.args.push_back(negation(depth + 1));
    return f;
  }

  // atom := '(' state ')' | true | false | success | failure | stuck | init | NAME | "NAME"
  //       | 'n' '(' NAME ')' cmp COUNT
  StateFormula atom(int depth) {
    const Token& t = peek();
    StateFormula f;
    f.column = t.column;
    if (t.kind == Token::Kind::LParen) {
      next();
      deeper(depth + 1, t.column);
      f = state(depth + 1);
      expect(Token::Kind::RParen, "')' to close the '(' at column " + std::to_string(t.column));
      return f;
    }
    if (t.kind == Token::Kind::Ident && t.text == "n" && peek(1).kind == Token::Kind::LParen) return count();
    if (t.kind == Token::Kind::Ident && t.text == "sent" && peek(1).kind == Token::Kind::LParen) return sent();
    if (t.kind == Token::Kind::Ident && peek(1).kind == Token::Kind::LParen)
      fail(p_, t.column, "'" + t.text + "(...)' is not a predicate here: the predicates are n(m) (robots in internal state m) "
                                        "and sent(c) (message c sent in the round)");
    if (t.kind == Token::Kind::Ident || t.kind == Token::Kind::String) {
      next();
      const bool quoted = t.kind == Token::Kind::String;
      if (!quoted && is_operator_word(t.text))
        fail(p_, t.column, "expected a state formula, found the operator '" + t.text + "' (a task state named " + t.text +
                               " is written \"" + t.text + "\")");
      if (!quoted && t.text == "true") f.kind = StateFormula::Kind::True;
      else if (!quoted && t.text == "false") f.kind = StateFormula::Kind::False;
      else if (t.text == "success") f.kind = StateFormula::Kind::Success;
      else if (t.text == "failure") f.kind = StateFormula::Kind::Failure;
      else if (t.text == "stuck") f.kind = StateFormula::Kind::Stuck;
      else if (t.text == "init") f.kind = StateFormula::Kind::Init;
      else {
        f.kind = StateFormula::Kind::TaskState;
        f.name = t.text;
      }
      return f;
    }
    fail(p_, t.column, "expected a state formula (a task state, success, failure, stuck, init, n(m) >= k, sent(c), '!', '('), found " + describe(t));
  }

  StateFormula count() {
    StateFormula f;
    f.kind = StateFormula::Kind::Count;
    f.column = next().column;  // n
    next();                    // (
    const Token& name = next();
    if (name.kind != Token::Kind::Ident && name.kind != Token::Kind::String)
      fail(p_, name.column, "expected an internal state's name in n(...), found " + describe(name));
    f.name = name.text;
    expect(Token::Kind::RParen, "')' after the internal state's name");
    const Token& op = next();
    auto c = comparison(op.kind);
    if (!c) fail(p_, op.column, "expected a comparison (< <= > >= = !=) after n(" + f.name + "), found " + describe(op));
    f.cmp = *c;
    f.count = whole(next(), 1'000'000'000, "a number of robots");
    return f;
  }

  // sent(c): message c was sent in the latest round whose step 3 has happened (docs/exact-analysis.md).
  StateFormula sent() {
    StateFormula f;
    f.kind = StateFormula::Kind::Sent;
    f.column = next().column;  // sent
    next();                    // (
    const Token& name = next();
    if (name.kind != Token::Kind::Ident && name.kind != Token::Kind::String)
      fail(p_, name.column, "expected a message's name in sent(...), found " + describe(name));
    f.name = name.text;
    expect(Token::Kind::RParen, "')' after the message's name");
    return f;
  }

  Property& p_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

void bind(StateFormula& f, const Property& p, const Model& model) {
  for (auto& a : f.args) bind(a, p, model);
  const bool builtin = f.kind == StateFormula::Kind::Success || f.kind == StateFormula::Kind::Failure ||
                       f.kind == StateFormula::Kind::Stuck || f.kind == StateFormula::Kind::Init;
  if (builtin) {
    const std::string word = to_string(f);
    if (model.world.states.find(word))
      fail(p, f.column, "'" + word + "' is the built-in label here, but the model also has a task state named " + word +
                            "; rename that task state to ask about it");
  }
  if (f.kind == StateFormula::Kind::TaskState) {
    auto id = model.world.states.find(f.name);
    if (!id) {
      std::string known;
      for (int s = 0; s < model.state_count() && s < 12; ++s) known += (s ? ", " : "") + model.state_name(s);
      if (model.state_count() > 12) known += ", ...";
      fail(p, f.column, "'" + f.name + "' is not a task state of the model (its task states: " + known + ")");
    }
    f.id = *id;
  }
  if (f.kind == StateFormula::Kind::Count) {
    std::optional<int> id;
    if (model.controller) id = model.controller->istates.find(f.name);
    if (!id) fail(p, f.column, "'" + f.name + "' in n(" + f.name + ") is not an internal state of the controller");
    f.id = *id;
  }
  if (f.kind == StateFormula::Kind::Sent) {
    std::optional<int> id;
    if (model.controller) id = model.controller->messages.find(f.name);
    if (!id) {
      std::string known;
      if (model.controller)
        for (int c = 0; c < model.controller->messages.size() && c < 12; ++c) known += (c ? ", " : "") + model.controller->messages.name(c);
      fail(p, f.column, "'" + f.name + "' in sent(" + f.name + ") is not a message of the controller" +
                            (known.empty() ? std::string(" (it has no messages)") : " (its messages: " + known + ")"));
    }
    f.id = *id;
  }
}

bool plain_name(const std::string& s) {
  if (s.empty() || !ident_start(s[0])) return false;
  for (char c : s)
    if (!ident_char(c)) return false;
  return !is_operator_word(s) && s != "true" && s != "false" && s != "n";
}

std::string name_text(const std::string& s) {
  if (plain_name(s)) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o.push_back('\\');
    o.push_back(c);
  }
  return o + "\"";
}

}  // namespace

std::string_view to_string(Comparison c) {
  switch (c) {
    case Comparison::Less: return "<";
    case Comparison::LessEqual: return "<=";
    case Comparison::Greater: return ">";
    case Comparison::GreaterEqual: return ">=";
    case Comparison::Equal: return "=";
    case Comparison::NotEqual: return "!=";
  }
  return "?";
}

template <class T>
static bool compare_any(const T& a, Comparison c, const T& b) {
  switch (c) {
    case Comparison::Less: return a < b;
    case Comparison::LessEqual: return a <= b;
    case Comparison::Greater: return a > b;
    case Comparison::GreaterEqual: return a >= b;
    case Comparison::Equal: return a == b;
    case Comparison::NotEqual: return a != b;
  }
  return false;
}
bool compare(long long a, Comparison c, long long b) { return compare_any(a, c, b); }
bool compare(const mpq_class& a, Comparison c, const mpq_class& b) { return compare_any(a, c, b); }

void StateFormula::messages_sent(std::vector<MessageId>& out) const {
  if (kind == Kind::Sent && std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  for (const auto& a : args) a.messages_sent(out);
}

bool StateFormula::uses_counts() const {
  if (kind == Kind::Count) return true;
  for (const auto& a : args)
    if (a.uses_counts()) return true;
  return false;
}

Property parse_property(const std::string& text, const std::string& source, int line) {
  Property p;
  p.text = text;
  p.source = source;
  p.line = line;
  if (text.size() > kMaxPropertyLength)
    throw InputError(SourceLoc{source, line, 1}, "the property is " + std::to_string(text.size()) + " characters long; at most " +
                                                     std::to_string(kMaxPropertyLength) + " are accepted");
  Parser(p).property();
  return p;
}

std::vector<Property> read_properties_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceLoc{path, 0, 0}, "cannot read this properties file");
  std::vector<Property> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line.compare(first, 2, "//") == 0) continue;
    out.push_back(parse_property(line, path, number));
    if (out.size() > 10000) throw InputError(SourceLoc{path, number, 1}, "more than 10000 properties in one file");
  }
  if (out.empty()) throw InputError(SourceLoc{path, 0, 0}, "the properties file holds no property");
  return out;
}

void bind_property(Property& property, const Model& model) {
  bind(property.path.left, property, model);
  bind(property.path.right, property, model);
  if (property.condition) bind(*property.condition, property, model);
}

std::string to_string(const StateFormula& f) {
  using K = StateFormula::Kind;
  auto operand = [](const StateFormula& a) {
    bool atomic = a.kind != K::And && a.kind != K::Or && a.kind != K::Implies;
    return atomic ? to_string(a) : "(" + to_string(a) + ")";
  };
  auto join = [&](const char* op) {
    std::string s;
    for (std::size_t i = 0; i < f.args.size(); ++i) s += (i ? op : "") + operand(f.args[i]);
    return s;
  };
  switch (f.kind) {
    case K::True: return "true";
    case K::False: return "false";
    case K::Success: return "success";
    case K::Failure: return "failure";
    case K::Stuck: return "stuck";
    case K::Init: return "init";
    case K::TaskState: return name_text(f.name);
    case K::Count: return "n(" + name_text(f.name) + ") " + std::string(to_string(f.cmp)) + " " + std::to_string(f.count);
    case K::Sent: return "sent(" + name_text(f.name) + ")";
    case K::Not: return "!" + operand(f.args[0]);
    case K::And: return join(" & ");
    case K::Or: return join(" | ");
    case K::Implies: return join(" => ");
  }
  return "?";
}

std::string to_string(const Property& p) {
  std::string s = p.op == Property::Operator::Probability ? "P" : "R{\"rounds\"}";
  s += p.cmp ? std::string(to_string(*p.cmp)) + p.bound_text : "=?";
  s += " [ ";
  std::string bound = p.path.rounds ? "<=" + std::to_string(*p.path.rounds) : "";
  switch (p.path.kind) {
    case PathFormula::Kind::Finally: s += "F" + bound + " " + to_string(p.path.right); break;
    case PathFormula::Kind::Globally: s += "G" + bound + " " + to_string(p.path.right); break;
    case PathFormula::Kind::Until: {
      auto operand = [](const StateFormula& a) {
        using K = StateFormula::Kind;
        bool atomic = a.kind != K::And && a.kind != K::Or && a.kind != K::Implies;
        return atomic ? to_string(a) : "(" + to_string(a) + ")";
      };
      s += operand(p.path.left) + " U" + bound + " " + operand(p.path.right);
      break;
    }
  }
  if (p.condition) s += " {" + to_string(*p.condition) + "}";
  return s + " ]";
}

}  // namespace mrsc
