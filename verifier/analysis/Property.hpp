// The property language of `mrsc query`: a subset of PCTL with a rounds reward, as PRISM users write
// it (docs/exact-analysis.md, "Properties"); the syntax tree, its parser and the binding of its names.
#pragma once

#include "mrsc/model/Model.hpp"

#include <gmpxx.h>

#include <optional>
#include <string>
#include <vector>

namespace mrsc {

enum class Comparison { Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual };

std::string_view to_string(Comparison c);
bool compare(long long a, Comparison c, long long b);
bool compare(const mpq_class& a, Comparison c, const mpq_class& b);

// A formula that holds or not at one moment of a trial. And/Or hold all their operands in one node,
// so a long chain `a & b & c ...` is one level deep; only parentheses and `!` nest, and the parser
// bounds how deeply (kMaxPropertyNesting).
struct StateFormula {
  enum class Kind { True, False, Success, Failure, Stuck, Init, TaskState, Count, Sent, Not, And, Or, Implies };
  Kind kind = Kind::True;
  int column = 0;            // 1-based column in the property text where the formula starts
  std::string name;          // TaskState, Count, Sent: the name as written
  int id = -1;               // after bind_property: the StateId (TaskState), IStateId (Count) or MessageId (Sent)
  Comparison cmp = Comparison::GreaterEqual;  // Count: n(name) cmp count
  long long count = 0;
  std::vector<StateFormula> args;  // Not: one; And, Or: two or more; Implies: two

  bool uses_counts() const;
  void messages_sent(std::vector<MessageId>& out) const;  // the bound ids of its sent(c) atoms, appended once each
};

// F, G and U, each optionally bounded by a number of rounds (`F<=K`).
struct PathFormula {
  enum class Kind { Finally, Globally, Until };
  Kind kind = Kind::Finally;
  std::optional<long long> rounds;  // the bound K, when given
  StateFormula left;                // Until: the left operand
  StateFormula right;               // Finally, Globally: the operand; Until: the right operand
};

struct Property {
  enum class Operator { Probability, Rounds };  // P[...] and R{"rounds"}[...]
  Operator op = Operator::Probability;
  std::optional<Comparison> cmp;  // P>=b: a verdict; absent for a query P=?
  mpq_class bound;                // b, exactly as written (0.9 is 9/10)
  std::string bound_text;
  PathFormula path;
  // P=? [ F phi {psi} ]: the probability of F phi given F psi (psi holds at some moment), PRISM's
  // conditional form; only after an unbounded F. Undefined when P(F psi) = 0 (AnalysisError).
  std::optional<StateFormula> condition;
  std::string text;    // the property as given
  std::string source;  // where it came from, for messages: "<property 2>" or "props.txt"
  int line = 1;        // its line in `source`

  bool is_query() const { return !cmp.has_value(); }
  bool uses_counts() const { return path.left.uses_counts() || path.right.uses_counts() || (condition && condition->uses_counts()); }
  // The messages its sent(c) atoms ask about (bound ids, each once): the chain must record them.
  std::vector<MessageId> messages_sent() const {
    std::vector<MessageId> out;
    path.left.messages_sent(out);
    path.right.messages_sent(out);
    if (condition) condition->messages_sent(out);
    return out;
  }
};

// Deepest nesting of parentheses and negations the parser accepts; deeper input is an InputError.
inline constexpr int kMaxPropertyNesting = 64;
// Longest property text accepted.
inline constexpr std::size_t kMaxPropertyLength = 100000;
// Largest round bound F<=K (the same limit as analyze --horizon).
inline constexpr long long kMaxPropertyRounds = 100'000'000;

// Parses one property. Throws InputError at source:line:column, with the text and a caret under
// the column, for anything outside the grammar of docs/exact-analysis.md.
Property parse_property(const std::string& text, const std::string& source, int line = 1);

// Reads a properties file: one property per line; blank lines and lines starting with // are
// skipped. Throws InputError (file:line:column) for the first property that does not parse.
std::vector<Property> read_properties_file(const std::string& path);

// Resolves task state and internal state names against the model. Throws InputError at the name's
// column when a name is unknown, or when a task state's name is also a built-in label.
void bind_property(Property& property, const Model& model);

// The property in a normal form (single spaces, quotes where a name needs them).
std::string to_string(const Property& property);
std::string to_string(const StateFormula& formula);

}  // namespace mrsc
