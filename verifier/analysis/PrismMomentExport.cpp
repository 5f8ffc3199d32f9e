// PRISM explicit files for the moment chain (export --mid-round): every round padded to L steps, so
// that PRISM's step bounds count rounds and its labels see the task states entered mid-round.
#include "mrsc/verifier/analysis/Export.hpp"

#include "mrsc/verifier/analysis/ExportFile.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <regex>
#include <set>

namespace mrsc {

std::vector<std::string> prism_task_labels(const Model& model) {
  static const std::regex identifier("[_a-zA-Z][_a-zA-Z0-9]*");
  std::set<std::string> taken{"init", "deadlock", "success", "failure", "stuck"};
  std::vector<std::string> out;
  for (StateId s = 0; s < model.state_count(); ++s) {
    const std::string& name = model.state_name(s);
    out.push_back(std::regex_match(name, identifier) && !taken.count(name) ? name : "");
    if (!out.back().empty()) taken.insert(name);
  }
  for (StateId s = 0; s < model.state_count(); ++s) {
    if (!out[static_cast<std::size_t>(s)].empty()) continue;
    std::string name = "task_" + std::to_string(s);
    while (taken.count(name)) name += "_";
    taken.insert(name);
    out[static_cast<std::size_t>(s)] = name;
  }
  return out;
}

std::vector<std::string> prism_sent_labels(const Model& model, const std::vector<MessageId>& tracked, const std::vector<std::string>& task_labels) {
  static const std::regex identifier("[_a-zA-Z][_a-zA-Z0-9]*");
  std::set<std::string> taken{"init", "deadlock", "success", "failure", "stuck"};
  taken.insert(task_labels.begin(), task_labels.end());
  std::vector<std::string> out;
  for (std::size_t b = 0; b < tracked.size(); ++b) {
    const std::string& c = model.controller->messages.name(tracked[b]);
    std::string name = std::regex_match(c, identifier) ? "sent_" + c : "sent_" + std::to_string(b);
    while (taken.count(name)) name += "_";
    taken.insert(name);
    out.push_back(name);
  }
  return out;
}

template <class Scalar>
PrismFiles write_prism_moments(const Model& model, const AbsorbingChain<Scalar>& chain, const MomentChain<Scalar>& mc, const std::string& prefix) {
  using Kind = typename MomentChain<Scalar>::Kind;
  const int n = mc.size();
  const int L = mc.max_depth + 1;
  PrismFiles out;
  out.tra = prefix + ".tra";
  out.lab = prefix + ".lab";
  out.sta = prefix + ".sta";
  out.srew = prefix + ".srew";
  out.steps_per_round = L;

  // PRISM numbering: the first moment is state 0 (PRISM's initial state when no labels are read).
  auto pos = [&](int v) { return v == mc.initial ? 0 : (v == 0 ? mc.initial : v); };
  std::vector<int> moment_of(static_cast<std::size_t>(n));  // PRISM state -> the moment it is or copies
  for (int v = 0; v < n; ++v) moment_of[static_cast<std::size_t>(pos(v))] = v;
  std::vector<std::vector<std::pair<int, Scalar>>> rows(static_cast<std::size_t>(n));
  // A round that goes on from a moment at depth d reaches the next round start j only at the round's
  // step L: it first passes through L - 1 - d copies of j (j's labels, no reward). The copies of j
  // that are r steps before it are one state, shared by every round that leads there.
  std::map<std::pair<int, int>, int> copy;  // (moment j, steps r still to go) -> PRISM state
  auto ahead = [&](int j, int r) {
    int to = pos(j);
    for (int k = 1; k <= r; ++k) {  // copies nearer to j first, each leading to the one before
      auto [it, fresh] = copy.try_emplace({j, k}, -1);
      if (fresh) {
        it->second = static_cast<int>(rows.size());
        moment_of.push_back(j);
        rows.push_back({{to, Scalar(1)}});
      }
      to = it->second;
    }
    return to;
  };
  for (int v = 0; v < n; ++v) {
    if (mc.ended(v)) {
      rows[static_cast<std::size_t>(pos(v))].emplace_back(pos(v), Scalar(1));
      continue;
    }
    const int wait = L - 1 - mc.depth[static_cast<std::size_t>(v)];
    for (std::int64_t k = mc.next.begin[static_cast<std::size_t>(v)]; k < mc.next.begin[static_cast<std::size_t>(v) + 1]; ++k) {
      const int j = mc.next.index[static_cast<std::size_t>(k)];
      const int to = mc.starts_round(j) ? ahead(j, wait) : pos(j);
      rows[static_cast<std::size_t>(pos(v))].emplace_back(to, mc.next.value[static_cast<std::size_t>(k)]);
    }
  }
  const int states = static_cast<int>(rows.size());
  out.states = states;
  for (auto& r : rows) {
    std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    out.transitions += static_cast<std::int64_t>(r.size());
  }
  // All four are written, then committed: a failure while writing replaces none of them.
  OutputFile t(out.tra), l(out.lab), s(out.sta), r(out.srew);
  {
    std::FILE* f = t.stream();
    std::fprintf(f, "%d %lld\n", states, static_cast<long long>(out.transitions));
    for (int i = 0; i < states; ++i)
      for (const auto& [j, p] : rows[static_cast<std::size_t>(i)]) {
        std::fprintf(f, "%d %d ", i, j);
        write_probability(f, p);
        std::fputc('\n', f);
      }
  }
  const std::vector<char> stuck = moment_stuck(mc);
  {
    const std::vector<std::string> names = prism_task_labels(model);
    std::FILE* f = l.stream();
    const std::vector<std::string> sent = prism_sent_labels(model, chain.tracked_messages, names);
    std::fprintf(f, "0=\"init\" 1=\"success\" 2=\"failure\" 3=\"stuck\"");
    for (std::size_t s = 0; s < names.size(); ++s) std::fprintf(f, " %zu=\"%s\"", s + 4, names[s].c_str());
    for (std::size_t b = 0; b < sent.size(); ++b) std::fprintf(f, " %zu=\"%s\"", names.size() + 4 + b, sent[b].c_str());
    std::fprintf(f, "\n");
    for (int i = 0; i < states; ++i) {
      const int v = moment_of[static_cast<std::size_t>(i)];
      std::fprintf(f, "%d:", i);
      if (i == 0) std::fprintf(f, " 0");  // PRISM's initial state: the trial's first moment, never a copy
      if (mc.kind[static_cast<std::size_t>(v)] == Kind::Success) std::fprintf(f, " 1");
      if (mc.kind[static_cast<std::size_t>(v)] == Kind::Failure) std::fprintf(f, " 2");
      if (stuck[static_cast<std::size_t>(v)]) std::fprintf(f, " 3");
      std::fprintf(f, " %d", mc.task[static_cast<std::size_t>(v)] + 4);
      for (std::size_t b = 0; b < sent.size(); ++b)
        if (mc.sent[static_cast<std::size_t>(v)] >> b & 1u) std::fprintf(f, " %zu", names.size() + 4 + b);
      std::fprintf(f, "\n");
    }
  }
  {
    // Variables: s_cur's index, how the trial has ended (0 running, 1 success, 2 failure), whether it
    // is stuck (1: it can no longer end), and the robots per internal state at the start of the
    // moment's round. PRISM's -exact engine reads no imported labels, but these variables.
    std::FILE* f = s.stream();
    const Controller& c = *model.controller;
    std::fprintf(f, "(task,end,stuck");
    for (int m = 0; m < chain.classes(); ++m) std::fprintf(f, ",n_%s", class_name(c, chain, m).c_str());
    for (const std::string& v : prism_sent_labels(model, chain.tracked_messages, prism_task_labels(model))) std::fprintf(f, ",%s", v.c_str());
    std::fprintf(f, ")\n");
    for (int i = 0; i < states; ++i) {
      const int v = moment_of[static_cast<std::size_t>(i)];
      const Kind k = mc.kind[static_cast<std::size_t>(v)];
      std::fprintf(f, "%d:(%d,%d,%d", i, mc.task[static_cast<std::size_t>(v)], k == Kind::Success ? 1 : (k == Kind::Failure ? 2 : 0),
                   stuck[static_cast<std::size_t>(v)] ? 1 : 0);
      const std::uint32_t* counts = chain.counts_of(mc.round[static_cast<std::size_t>(v)]);
      for (int m = 0; m < chain.classes(); ++m) std::fprintf(f, ",%u", counts[m]);
      for (std::size_t b = 0; b < chain.tracked_messages.size(); ++b) std::fprintf(f, ",%u", mc.sent[static_cast<std::size_t>(v)] >> b & 1u);
      std::fprintf(f, ")\n");
    }
  }
  {
    // One round per round start: R{"rounds"}=? [ F target ] counts the rounds started before target.
    std::FILE* f = r.stream();
    int starts = 0;
    for (int v = 0; v < n; ++v) starts += mc.starts_round(v) ? 1 : 0;
    std::fprintf(f, "# Reward structure \"rounds\"\n# State rewards\n%d %d\n", states, starts);
    std::vector<int> at;
    for (int v = 0; v < n; ++v)
      if (mc.starts_round(v)) at.push_back(pos(v));
    std::sort(at.begin(), at.end());
    for (int i : at) std::fprintf(f, "%d 1\n", i);
  }
  out.tra_bytes = t.commit();
  out.lab_bytes = l.commit();
  out.sta_bytes = s.commit();
  out.srew_bytes = r.commit();
  return out;
}

template PrismFiles write_prism_moments<double>(const Model&, const AbsorbingChain<double>&, const MomentChain<double>&, const std::string&);
template PrismFiles write_prism_moments<mpq_class>(const Model&, const AbsorbingChain<mpq_class>&, const MomentChain<mpq_class>&,
                                                   const std::string&);

}  // namespace mrsc
