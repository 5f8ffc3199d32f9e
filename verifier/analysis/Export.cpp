// PRISM explicit format: .tra "states transitions" then "src dst prob" sorted by source; .lab the
// label names then "state: labels"; .sta the variable names then "i:(values)". Probabilities %.17g.
#include "verifier/analysis/Export.hpp"

#include "model/Errors.hpp"
#include "model/Files.hpp"
#include "verifier/analysis/TransientSystem.hpp"

#include <cstdio>

namespace mrsc {
namespace {

// The files are model/Files.hpp's OutputFile: written whole or not at all.
using File = OutputFile;

}  // namespace

PrismFiles write_prism(const Model& model, const AbsorbingChain<double>& chain, const std::string& prefix) {
  const int n = chain.size();
  const int success = n, failure = n + 1;
  PrismFiles out;
  out.tra = prefix + ".tra";
  out.lab = prefix + ".lab";
  out.sta = prefix + ".sta";
  out.states = n + 2;
  out.transitions = chain.transition_count() + 2;
  for (int i = 0; i < n; ++i) {
    out.transitions += chain.to_success[static_cast<std::size_t>(i)] > 0 ? 1 : 0;
    out.transitions += chain.to_failure[static_cast<std::size_t>(i)] > 0 ? 1 : 0;
  }
  // All three are written, then committed: a failure while writing replaces none of them.
  File t(out.tra), l(out.lab), s(out.sta);
  {
    std::fprintf(t.stream(), "%d %lld\n", out.states, static_cast<long long>(out.transitions));
    for (int i = 0; i < n; ++i) {
      for (std::int64_t k = chain.transitions.begin[static_cast<std::size_t>(i)]; k < chain.transitions.begin[static_cast<std::size_t>(i) + 1]; ++k)
        std::fprintf(t.stream(), "%d %d %.17g\n", i, chain.transitions.index[static_cast<std::size_t>(k)], chain.transitions.value[static_cast<std::size_t>(k)]);
      if (chain.to_success[static_cast<std::size_t>(i)] > 0) std::fprintf(t.stream(), "%d %d %.17g\n", i, success, chain.to_success[static_cast<std::size_t>(i)]);
      if (chain.to_failure[static_cast<std::size_t>(i)] > 0) std::fprintf(t.stream(), "%d %d %.17g\n", i, failure, chain.to_failure[static_cast<std::size_t>(i)]);
    }
    std::fprintf(t.stream(), "%d %d 1\n%d %d 1\n", success, success, failure, failure);
  }
  TransientSystem<double> sys = transient_system(chain);
  {
    std::fprintf(l.stream(), "0=\"init\" 1=\"success\" 2=\"failure\" 3=\"stuck\"\n");
    std::vector<char> trapped(static_cast<std::size_t>(n), 0);
    for (const auto& c : sys.closed_classes)
      for (int i : c) trapped[static_cast<std::size_t>(i)] = 1;
    for (int i = 0; i < n; ++i) {
      if (i == chain.initial && trapped[static_cast<std::size_t>(i)]) std::fprintf(l.stream(), "%d: 0 3\n", i);
      else if (i == chain.initial) std::fprintf(l.stream(), "%d: 0\n", i);
      else if (trapped[static_cast<std::size_t>(i)]) std::fprintf(l.stream(), "%d: 3\n", i);
    }
    std::fprintf(l.stream(), "%d: 1\n%d: 2\n", success, failure);
  }
  {
    // Variables: the task state's index (model order; -1 = success, -2 = failure) and the count of
    // robots in each internal state.
    const Controller& c = *model.controller;
    std::fprintf(s.stream(), "(task");
    for (int m = 0; m < chain.istates; ++m) std::fprintf(s.stream(), ",n_%s", c.istates.name(m).c_str());
    std::fprintf(s.stream(), ")\n");
    for (int i = 0; i < n; ++i) {
      std::fprintf(s.stream(), "%d:(%d", i, chain.task_state[static_cast<std::size_t>(i)]);
      for (int m = 0; m < chain.istates; ++m) std::fprintf(s.stream(), ",%u", chain.counts_of(i)[m]);
      std::fprintf(s.stream(), ")\n");
    }
    for (int k = 0; k < 2; ++k) {
      std::fprintf(s.stream(), "%d:(%d", n + k, -1 - k);
      for (int m = 0; m < chain.istates; ++m) std::fprintf(s.stream(), ",0");
      std::fprintf(s.stream(), ")\n");
    }
  }
  out.tra_bytes = t.commit();
  out.lab_bytes = l.commit();
  out.sta_bytes = s.commit();
  return out;
}

std::uint64_t write_dot(const Model& model, const AbsorbingChain<double>& chain, const std::string& path, int max_states) {
  if (chain.size() > max_states)
    throw InputError("the chain has " + std::to_string(chain.size()) + " states; --dot draws chains of at most " +
                     std::to_string(max_states) + " (use --prism for larger ones)");
  File d(path);
  auto esc = [](std::string s) {
    std::string o;
    for (char c : s) {
      if (c == '"' || c == '\\') o.push_back('\\');
      o.push_back(c);
    }
    return o;
  };
  std::fprintf(d.stream(), "digraph chain {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n");
  std::fprintf(d.stream(), "  success [shape=doublecircle, label=\"success\"];\n  failure [shape=doublecircle, label=\"failure\"];\n");
  for (int i = 0; i < chain.size(); ++i)
    std::fprintf(d.stream(), "  s%d [label=\"%s\"%s];\n", i, esc(describe_state(model, chain, i)).c_str(), i == chain.initial ? ", style=bold" : "");
  for (int i = 0; i < chain.size(); ++i) {
    for (std::int64_t k = chain.transitions.begin[static_cast<std::size_t>(i)]; k < chain.transitions.begin[static_cast<std::size_t>(i) + 1]; ++k)
      std::fprintf(d.stream(), "  s%d -> s%d [label=\"%.4g\"];\n", i, chain.transitions.index[static_cast<std::size_t>(k)], chain.transitions.value[static_cast<std::size_t>(k)]);
    if (chain.to_success[static_cast<std::size_t>(i)] > 0) std::fprintf(d.stream(), "  s%d -> success [label=\"%.4g\"];\n", i, chain.to_success[static_cast<std::size_t>(i)]);
    if (chain.to_failure[static_cast<std::size_t>(i)] > 0) std::fprintf(d.stream(), "  s%d -> failure [label=\"%.4g\"];\n", i, chain.to_failure[static_cast<std::size_t>(i)]);
  }
  std::fprintf(d.stream(), "}\n");
  return d.commit();
}

}  // namespace mrsc
