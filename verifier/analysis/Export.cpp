// PRISM explicit format for the round chain: .tra "states transitions" then "src dst prob" sorted by
// source; .lab the label names then "state: labels"; .sta the variable names then "i:(values)".
#include "mrsc/verifier/analysis/Export.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/analysis/ExportFile.hpp"
#include "mrsc/verifier/analysis/SelfLoop.hpp"
#include "mrsc/verifier/analysis/TransientSystem.hpp"

#include <cstdint>
#include <cstdio>
#include <vector>

namespace mrsc {

template <class Scalar>
PrismFiles write_prism(const Model& model, const AbsorbingChain<Scalar>& chain, const std::string& prefix) {
  const int n = chain.size();
  const int success = n, failure = n + 1;
  PrismFiles out;
  out.tra = prefix + ".tra";
  out.lab = prefix + ".lab";
  out.sta = prefix + ".sta";
  out.states = n + 2;
  out.transitions = chain.transition_count() + 2;
  for (int i = 0; i < n; ++i) {
    out.transitions += is_positive(chain.to_success[static_cast<std::size_t>(i)]) ? 1 : 0;
    out.transitions += is_positive(chain.to_failure[static_cast<std::size_t>(i)]) ? 1 : 0;
  }
  // All three are written, then committed: a failure while writing replaces none of them.
  OutputFile t(out.tra), l(out.lab), s(out.sta);
  {
    std::FILE* f = t.stream();
    std::fprintf(f, "%d %lld\n", out.states, static_cast<long long>(out.transitions));
    auto row = [&](int i, int j, const Scalar& p) {
      std::fprintf(f, "%d %d ", i, j);
      write_probability(f, p);
      std::fputc('\n', f);
    };
    std::vector<int> dst;  // one row's entries in file order, reused
    std::vector<Scalar> prob;
    for (int i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const std::int64_t b = chain.transitions.begin[u], e = chain.transitions.begin[u + 1];
      dst.clear();
      prob.clear();
      std::size_t self = SIZE_MAX;
      // PRISM's solvers divide by 1 - (self-loop); mrsc's by the row's exit plus its other
      // transitions (SparseSystem.hpp). Writing the self-loop as 1 - (the others) makes them one
      // number; moved by a few doubles where needed, the row summed in file order is then exactly 1
      // (SelfLoop.hpp). If rounding left nothing positive, the chain's own value is the start.
      Scalar others = chain.to_success[u] + chain.to_failure[u];
      for (std::int64_t k = b; k < e; ++k) {
        const int j = chain.transitions.index[static_cast<std::size_t>(k)];
        if (j == i) self = dst.size();
        else others += chain.transitions.value[static_cast<std::size_t>(k)];
        dst.push_back(j);
        prob.push_back(chain.transitions.value[static_cast<std::size_t>(k)]);
      }
      if (is_positive(chain.to_success[u])) dst.push_back(success), prob.push_back(chain.to_success[u]);
      if (is_positive(chain.to_failure[u])) dst.push_back(failure), prob.push_back(chain.to_failure[u]);
      if (self != SIZE_MAX) prob[self] = closing_self_loop(prob, self, others);
      for (std::size_t k = 0; k < dst.size(); ++k) row(i, dst[k], prob[k]);
    }
    std::fprintf(f, "%d %d 1\n%d %d 1\n", success, success, failure, failure);
  }
  TransientSystem<Scalar> sys = transient_system(chain);
  {
    // stuck: the chain states from which neither success nor failure can be reached (a trial there
    // never ends), the set analyze counts as stuck_states.
    std::FILE* f = l.stream();
    std::fprintf(f, "0=\"init\" 1=\"success\" 2=\"failure\" 3=\"stuck\"\n");
    for (int i = 0; i < n; ++i) {
      const bool stuck = !sys.can_end[static_cast<std::size_t>(i)];
      if (i == chain.initial && stuck) std::fprintf(f, "%d: 0 3\n", i);
      else if (i == chain.initial) std::fprintf(f, "%d: 0\n", i);
      else if (stuck) std::fprintf(f, "%d: 3\n", i);
    }
    std::fprintf(f, "%d: 1\n%d: 2\n", success, failure);
  }
  {
    // Variables: the task state's index (model order; -1 = success, -2 = failure) and the count of
    // robots in each internal state (of a class under its smallest member when lumped).
    std::FILE* f = s.stream();
    const Controller& c = *model.controller;
    std::fprintf(f, "(task");
    for (int m = 0; m < chain.classes(); ++m) std::fprintf(f, ",n_%s", class_name(c, chain, m).c_str());
    std::fprintf(f, ")\n");
    for (int i = 0; i < n; ++i) {
      std::fprintf(f, "%d:(%d", i, chain.task_state[static_cast<std::size_t>(i)]);
      for (int m = 0; m < chain.classes(); ++m) std::fprintf(f, ",%u", chain.counts_of(i)[m]);
      std::fprintf(f, ")\n");
    }
    for (int k = 0; k < 2; ++k) {
      std::fprintf(f, "%d:(%d", n + k, -1 - k);
      for (int m = 0; m < chain.classes(); ++m) std::fprintf(f, ",0");
      std::fprintf(f, ")\n");
    }
  }
  out.tra_bytes = t.commit();
  out.lab_bytes = l.commit();
  out.sta_bytes = s.commit();
  return out;
}

template <class Scalar>
std::uint64_t write_dot(const Model& model, const AbsorbingChain<Scalar>& chain, const std::string& path, int max_states) {
  if (chain.size() > max_states)
    throw InputError("the chain has " + std::to_string(chain.size()) + " states; --dot draws chains of at most " +
                     std::to_string(max_states) + " (use --prism for larger ones)");
  OutputFile d(path);
  std::FILE* f = d.stream();
  std::fprintf(f, "digraph chain {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n");
  std::fprintf(f, "  success [shape=doublecircle, label=\"success\"];\n  failure [shape=doublecircle, label=\"failure\"];\n");
  for (int i = 0; i < chain.size(); ++i)
    std::fprintf(f, "  s%d [label=\"%s\"%s];\n", i, dot_escaped(describe_state(model, chain, i)).c_str(), i == chain.initial ? ", style=bold" : "");
  for (int i = 0; i < chain.size(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    for (std::int64_t k = chain.transitions.begin[u]; k < chain.transitions.begin[u + 1]; ++k)
      std::fprintf(f, "  s%d -> s%d [label=\"%.4g\"];\n", i, chain.transitions.index[static_cast<std::size_t>(k)],
                   to_double(chain.transitions.value[static_cast<std::size_t>(k)]));
    if (is_positive(chain.to_success[u])) std::fprintf(f, "  s%d -> success [label=\"%.4g\"];\n", i, to_double(chain.to_success[u]));
    if (is_positive(chain.to_failure[u])) std::fprintf(f, "  s%d -> failure [label=\"%.4g\"];\n", i, to_double(chain.to_failure[u]));
  }
  std::fprintf(f, "}\n");
  return d.commit();
}

template PrismFiles write_prism<double>(const Model&, const AbsorbingChain<double>&, const std::string&);
template PrismFiles write_prism<mpq_class>(const Model&, const AbsorbingChain<mpq_class>&, const std::string&);
template std::uint64_t write_dot<double>(const Model&, const AbsorbingChain<double>&, const std::string&, int);
template std::uint64_t write_dot<mpq_class>(const Model&, const AbsorbingChain<mpq_class>&, const std::string&, int);

}  // namespace mrsc
