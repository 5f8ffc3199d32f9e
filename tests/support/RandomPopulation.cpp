// The random population-world generator: every feature of the population semantics (views with and
// without self, misperception, predicates with self and share conditions, switches that may not take
// effect, branching targets, corridors, tolerance) appears over a few dozen seeds.
#include "support/RandomPopulation.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace mrsc::test {
namespace {

class Rng {  // splitmix64, as RandomModel.cpp: the same numbers everywhere
public:
  explicit Rng(std::uint64_t seed) : state_(seed * 0x2545f4914f6cdd1dULL + 17) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }
  bool chance(int num, int den) { return below(den) < num; }

private:
  std::uint64_t state_;
};

std::string role(int r) {
  std::string s = "P";
  s += std::to_string(r);
  return s;
}

// A random allocation of n robots over R roles.
std::vector<int> allocation(Rng& rng, int R, int n) {
  std::vector<int> a(static_cast<std::size_t>(R), 0);
  for (int i = 0; i < n; ++i) ++a[static_cast<std::size_t>(rng.below(R))];
  return a;
}

std::string counts_text(const std::vector<int>& a) {
  std::string s = "{";
  bool first = true;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (a[r] == 0) continue;
    s += (first ? "" : ", ") + role(static_cast<int>(r)) + ": " + std::to_string(a[r]);
    first = false;
  }
  return s + "}";
}

// The same allocation as shares ("100/3%" is exactly 1/3), for models with a tolerance.
std::string shares_text(const std::vector<int>& a, int n) {
  std::string s = "{";
  bool first = true;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (a[r] == 0) continue;
    s += (first ? "" : ", ") + role(static_cast<int>(r)) + ": \"" + std::to_string(100 * a[r]) + "/" + std::to_string(n) + "%\"";
    first = false;
  }
  return s + "}";
}

const char* kOps[] = {"<", "<=", ">", ">=", "=", "!="};
const char* kShares[] = {"0%", "1/3", "50%", "2/3", "100%"};
const char* kProbabilities[] = {"1", "1", "1/2", "1/3", "2/3"};

}  // namespace

std::string random_population_yaml(std::uint64_t seed) {
  Rng rng(seed);
  const int R = rng.between(2, 3);
  const int N = rng.between(2, 3);
  std::ostringstream y;
  y << "format: mrsc/1\nname: random population " << seed << "\nrobots: " << N << "\nworld:\n  kind: population\n  roles: [";
  for (int r = 0; r < R; ++r) y << (r ? ", " : "") << role(r);
  y << "]\n";
  const bool self = rng.chance(1, 3);
  const int others = self ? rng.between(0, N - 1) : rng.between(1, N - 1);
  y << "  view: {others: " << others << ", self: " << (self ? "true" : "false") << "}\n";
  if (rng.chance(1, 3)) {
    const int a = rng.below(R), b = (a + 1 + rng.below(R - 1)) % R;
    y << "  misperceive: {" << role(a) << ": {" << role(b) << ": 1/4}}\n";
  }
  int observations = rng.between(2, 4);
  y << "  observations:\n";
  for (int i = 0; i < observations; ++i) {
    y << "    \"<o" << i << ">\": {";
    bool first = true;
    if (rng.chance(1, 2)) {
      y << "self: " << role(rng.below(R));
      first = false;
    }
    const int conditions = rng.between(0, 2);
    std::vector<int> used;
    for (int k = 0; k < conditions; ++k) {
      const int r = rng.below(R);
      if (std::find(used.begin(), used.end(), r) != used.end()) continue;
      used.push_back(r);
      y << (first ? "" : ", ") << role(r) << ": \"" << kOps[rng.below(6)] << " " << kShares[rng.below(5)] << "\"";
      first = false;
    }
    y << "}\n";
  }
  if (rng.chance(1, 2)) y << "    \"<o" << observations++ << ">\": {}\n";  // a catch-all: something is always seen
  y << "  actions:\n";
  for (int r = 0; r < R; ++r) y << "    \"<to-" << role(r) << ">\": {switch: " << role(r) << ", p: " << kProbabilities[rng.below(5)] << "}\n";

  // The task: a chain with a branch now and then, children of one state all different.
  const bool tolerant = rng.chance(1, 4);
  const int states = rng.between(2, 4);
  std::vector<std::vector<int>> target;
  std::vector<std::pair<int, int>> edges;
  target.push_back(allocation(rng, R, N));
  for (int s = 1; s < states; ++s) {
    const int parent = rng.chance(1, 4) && s >= 2 ? s - 2 : s - 1;
    std::vector<int> a = allocation(rng, R, N);
    for (int tries = 0; tries < 8; ++tries) {
      bool clash = a == target[static_cast<std::size_t>(parent)];
      for (const auto& [from, to] : edges)
        if (from == parent && target[static_cast<std::size_t>(to)] == a) clash = true;
      if (!clash) break;
      a = allocation(rng, R, N);
    }
    bool clash = false;
    for (const auto& [from, to] : edges)
      if (from == parent && target[static_cast<std::size_t>(to)] == a) clash = true;
    if (clash) break;
    target.push_back(a);
    edges.emplace_back(parent, s);
  }
  std::vector<char> leaf(target.size(), 1);
  for (const auto& [from, to] : edges) leaf[static_cast<std::size_t>(from)] = 0;
  y << "task:\n  states:\n";
  for (std::size_t s = 0; s < target.size(); ++s)
    y << "    T" << s << ": " << (tolerant ? shares_text(target[s], N) : counts_text(target[s])) << "\n";
  if (tolerant) y << "  tolerance: 0%\n";
  y << "  start: T0\n  terminal: [";
  bool first = true;
  for (std::size_t s = 0; s < target.size(); ++s)
    if (leaf[s]) {
      y << (first ? "" : ", ") << "T" << s;
      first = false;
    }
  y << "]\n  edges: [";
  for (std::size_t e = 0; e < edges.size(); ++e) y << (e ? ", " : "") << "[T" << edges[e].first << ", T" << edges[e].second << "]";
  y << "]\n";
  if (rng.chance(1, 4) && !leaf[0]) y << "  corridors:\n    T0: {" << role(rng.below(R)) << ": \"" << kOps[rng.below(4)] << " " << kShares[rng.below(5)] << "\"}\n";

  // The controller: two internal states, a message, rules with simple probabilities.
  y << "controller:\n  istate:\n";
  const int istate = rng.between(0, 2);
  for (int i = 0; i < istate; ++i)
    y << "    - \"IState(" << (rng.chance(1, 2) ? "*" : "m0") << ", <o" << rng.below(observations) << ">, m" << rng.between(0, 1)
      << ") = " << kProbabilities[rng.below(5)] << "\"\n";
  if (istate == 0) y << "    []\n";
  y << "  comm:\n";
  const int comm = rng.between(0, 2);
  for (int i = 0; i < comm; ++i) y << "    - \"Comm(<o" << rng.below(observations) << ">, c" << rng.below(2) << ") = " << kProbabilities[rng.below(5)] << "\"\n";
  if (comm == 0) y << "    []\n";
  y << "  act:\n";
  const int act = rng.between(2, 5);
  for (int i = 0; i < act; ++i) {
    const char* in = rng.chance(2, 3) ? "*" : (rng.chance(1, 2) ? "m0" : "m1");
    std::string needs = comm > 0 && rng.chance(1, 3) ? "c" + std::to_string(rng.below(2)) : "";
    y << "    - \"Act(<o" << rng.below(observations) << ">, " << in << ", {" << needs << "}, <to-" << role(rng.below(R)) << ">) = "
      << kProbabilities[rng.below(5)] << "\"\n";
  }
  return y.str();
}

}  // namespace mrsc::test
