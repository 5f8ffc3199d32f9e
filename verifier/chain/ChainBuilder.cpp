// Compiles task + controller + N robots into the absorbing chain of docs/exact-analysis.md by
// breadth-first exploration from the initial state, one RoundKernel call per reachable state.
#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/chain/Dual.hpp"
#include "mrsc/verifier/chain/Interval.hpp"
#include "mrsc/verifier/chain/RatFun.hpp"
#include "mrsc/util/FlatKeyMap.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <sstream>

namespace mrsc {
namespace {

// The kernel's own check that a round's distribution is a distribution.
void check_row_sum(const Model& model, int robots, double sum, const std::string& where) {
  double tol = 1e-9 * (robots + 1.0) + 1e-12;  // the reader allows 1e-9 per distribution
  if (!(std::fabs(sum - 1.0) <= tol)) {
    std::ostringstream o;
    o.precision(17);
    o << "internal check failed: one round from " << where << " has total probability " << sum
      << " instead of 1 (model " << model.file << "); please report this";
    throw AnalysisError(o.str());
  }
}
void check_row_sum(const Model& model, int, const mpq_class& sum, const std::string& where) {
  if (sum != 1)
    throw AnalysisError("internal check failed: one round from " + where + " has exact total probability " + sum.get_str() +
                        " instead of 1 (model " + model.file + "); please report this");
}

void check_row_sum(const Model& model, int robots, const Dual& sum, const std::string& where) {
  check_row_sum(model, robots, sum.v, where);
  for (double g : sum.d)
    if (!(std::fabs(g) <= 1e-9 * (robots + 1.0)))
      throw AnalysisError("internal check failed: the derivatives of one round from " + where + " do not sum to 0; please report this");
}

// An interval round must contain a distribution: its enclosure of the total contains 1 (within the
// reader's tolerance, as for doubles).
void check_row_sum(const Model& model, int robots, const Interval& sum, const std::string& where) {
  const double tol = 1e-9 * (robots + 1.0) + 1e-12;
  if (!(sum.lo <= 1.0 + tol && sum.hi >= 1.0 - tol)) {
    std::ostringstream o;
    o.precision(17);
    o << "internal check failed: one round from " << where << " has total probability in [" << sum.lo << ", " << sum.hi
      << "], which does not contain 1 (model " << model.file << "); please report this";
    throw AnalysisError(o.str());
  }
}

// A parametric round sums to the constant function 1, exactly.
void check_row_sum(const Model& model, int, const RatFun& sum, const std::string& where) {
  if (!(sum == RatFun(1)))
    throw AnalysisError("internal check failed: one round from " + where + " has total probability " + sum.sympy() +
                        " instead of 1 (model " + model.file + "); please report this");
}

// Bytes of one probability in the chain, heap included (MemoryBudget.hpp): rationals of a real chain
// carry a few limbs in numerator and denominator; a Dual its derivative vector.
std::uint64_t scalar_bytes(const double*, std::size_t) { return sizeof(double); }
std::uint64_t scalar_bytes(const mpq_class*, std::size_t) { return sizeof(mpq_class) + 4 * sizeof(mp_limb_t); }
std::uint64_t scalar_bytes(const Dual*, std::size_t parameters) { return sizeof(Dual) + 8 * parameters; }
std::uint64_t scalar_bytes(const Interval*, std::size_t) { return sizeof(Interval); }
std::uint64_t scalar_bytes(const RatFun*, std::size_t) { return sizeof(RatFun) + 4 * sizeof(mp_limb_t) + 256; }  // a guess: GiNaC trees

}  // namespace

template <class Scalar>
std::string describe_state(const Model& model, const AbsorbingChain<Scalar>& chain, int i) {
  std::string out = "(" + model.state_name(chain.task_state[static_cast<std::size_t>(i)]);
  const std::uint32_t* n = chain.counts_of(i);
  const Controller& c = *model.controller;
  const StateId s = chain.task_state[static_cast<std::size_t>(i)];
  bool first = true;
  for (int k = 0; k < chain.classes(); ++k) {
    if (n[k] == 0) continue;
    const int m = k % chain.istates;
    out += first ? ", " : " ";
    // A lumped class is named by all its members: "m1|m3:4" is 4 robots in m1 or m3; where roles
    // matter the role comes first: "Red/m0:7" (or "Red:7" for a controller with one internal state).
    std::string name = c.istates.name(m);
    if (!chain.representative.empty()) {
      const auto& rep = chain.representative[static_cast<std::size_t>(s)];
      for (int j = m + 1; j < chain.istates; ++j)
        if (rep[static_cast<std::size_t>(j)] == m) name += "|" + c.istates.name(j);
    }
    if (!chain.role_names.empty()) {
      const std::string& role = chain.role_names[static_cast<std::size_t>(k / chain.istates)];
      name = chain.istates == 1 ? role : role + "/" + name;
    }
    out += name + ":" + std::to_string(n[k]);
    first = false;
  }
  if (!chain.sent.empty() && chain.sent[static_cast<std::size_t>(i)] != 0) {  // sent(c) labels: what the last round sent
    out += "; sent";
    for (std::size_t b = 0; b < chain.tracked_messages.size(); ++b)
      if (chain.sent[static_cast<std::size_t>(i)] >> b & 1u) out += " " + c.messages.name(chain.tracked_messages[b]);
  }
  return out + ")";
}

template <class Scalar>
AbsorbingChain<Scalar> build_chain(const Model& model, const BuildOptions& options) {
  if (!model.controller) throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller to analyse");
  auto t0 = std::chrono::steady_clock::now();
  AbsorbingChain<Scalar> chain;
  chain.robots = model.robots;
  RoundKernel<Scalar> kernel(model, options.track_rules, options.iid_path, options.parameters, options.world);
  const bool track_sent = !options.track_sent.empty();
  if (options.track_sent.size() > 16)
    throw LimitError("the chain can record at most 16 messages for sent(c); " + std::to_string(options.track_sent.size()) + " were asked for");
  if (track_sent) kernel.track_messages(options.track_sent);
  chain.tracked_messages = options.track_sent;
  const WorldFunctions& world = kernel.world();
  chain.istates = model.controller->istates.size();
  chain.roles = world.role_count();
  if (world.roles_matter())
    for (RoleId r = 0; r < chain.roles; ++r) chain.role_names.push_back(world.role_name(r));
  const std::size_t M = static_cast<std::size_t>(chain.classes());
  IStateLumping lumping;
  if (options.lump) lumping = kernel.lumping();
  chain.representative = lumping.representative;
  FlatKeyMap<int> index;  // (task state, [messages sent,] counts) -> chain state + 1
  const std::size_t head = track_sent ? 2 : 1;
  std::vector<std::uint32_t> key(M + head);
  std::vector<std::uint64_t> per_task_state(static_cast<std::size_t>(model.state_count()), 0);

  // The --max-states message, with what was reached so far; `round_from` names the task state of a
  // single round that alone leads to more states than that (the kernel's guard), which had found
  // `found` distinct successors when it stopped.
  auto too_many = [&](std::optional<StateId> round_from, std::uint64_t found) {
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream o;
    o << "the chain has more than --max-states " << options.max_states << " states: stopped after reaching "
      << chain.size() << " states (" << chain.transitions.begin.size() - 1 << " explored) in " << secs << " s";
    if (round_from)
      o << ", in a round from task state '" << model.state_name(*round_from)
        << "' that alone leads to more states than that (stopped inside the round after finding " << found
        << " distinct successors)";
    o << ". States so far per task state:";
    for (StateId t = 0; t < model.state_count(); ++t)
      if (per_task_state[static_cast<std::size_t>(t)] > 0) o << " " << model.state_name(t) << " " << per_task_state[static_cast<std::size_t>(t)];
    o << ". Raise --max-states (memory is about 200 bytes per state plus transitions), lower --robots, or use mrsc simulate.";
    throw LimitError(o.str());
  };
  // Inside a round the kernel counts its distinct successors by the chain's own keys (lumped counts,
  // segments of moves merged), so each one it counts is a chain state of its own.
  kernel.set_guard(options.stop, options.max_states, lumping.trivial() ? nullptr : &lumping,
                   [&](StateId s, std::uint64_t found) { too_many(s, found); });

  auto intern = [&](StateId s, const std::uint32_t* n, std::uint32_t sent) -> int {
    key[0] = static_cast<std::uint32_t>(s);
    if (track_sent) key[1] = sent;
    lumping.canonicalize(s, n, key.data() + head, M);
    int& slot = index[key];
    if (slot == 0) {
      if (static_cast<std::uint64_t>(chain.size()) >= options.max_states) too_many(std::nullopt, 0);
      slot = chain.size() + 1;
      chain.task_state.push_back(s);
      if (track_sent) chain.sent.push_back(sent);
      chain.counts.insert(chain.counts.end(), key.begin() + static_cast<std::ptrdiff_t>(head), key.end());
      ++per_task_state[static_cast<std::size_t>(s)];
    }
    return slot - 1;
  };

  std::vector<std::uint32_t> initial(M, 0u);
  const std::vector<std::uint32_t> initial_roles = world.initial_roles();
  for (RoleId r = 0; r < chain.roles; ++r)
    initial[static_cast<std::size_t>(r * chain.istates + model.controller->initial)] = initial_roles[static_cast<std::size_t>(r)];
  chain.initial = intern(model.task.start, initial.data(), 0u);

  RoundDistribution<Scalar> round;
  std::vector<std::uint32_t> n(M);
  const std::uint64_t bytes_per_p =
      scalar_bytes(static_cast<const Scalar*>(nullptr), options.parameters ? static_cast<std::size_t>(options.parameters->count) : 0);
  for (int i = 0; i < chain.size(); ++i) {  // states are appended while exploring: breadth first
    if (options.stop && (i & 15) == 0)
      options.stop->report(Progress{"building the chain", "states explored", static_cast<std::uint64_t>(i), 0,
                                    static_cast<std::uint64_t>(chain.size() - i)});
    if (options.max_transitions > 0 && chain.transitions.value.size() > options.max_transitions)
      throw LimitError("the chain has more than " + std::to_string(options.max_transitions) + " transitions: stopped after " +
                       std::to_string(chain.size()) + " states (" + std::to_string(i) + " explored)");
    if (options.max_memory > 0 && i % 64 == 0) {
      const std::uint64_t need = chain_memory_estimate(static_cast<std::uint64_t>(chain.size()),
                                                       static_cast<std::uint64_t>(chain.transitions.value.size()), M + 1, bytes_per_p);
      if (need > options.max_memory) {
        double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::ostringstream o;
        o.precision(3);
        o << "the chain does not fit in memory: after " << chain.size() << " states (" << i << " explored) and "
          << chain.transitions.value.size() << " transitions in " << secs << " s it holds about " << need / 1e9
          << " GB, more than the " << options.max_memory / 1e9 << " GB it may use (60% of this machine's memory). "
          << "Lower --robots, or use mrsc simulate.";
        throw LimitError(o.str());
      }
    }
    StateId s = chain.task_state[static_cast<std::size_t>(i)];
    std::copy(chain.counts_of(i), chain.counts_of(i) + M, n.begin());
    kernel.round(s, n.data(), round);

    Scalar total(0);
    // Merge targets by chain index (several (s', n') keys cannot collide, but keep rows sorted).
    std::map<int, Scalar> row;
    for (std::size_t k = 0; k < round.size(); ++k) {
      if (!is_positive(round.target_p[k])) continue;
      int j = intern(round.target_state[k], &round.target_counts[k * M], round.target_sent[k]);
      row[j] += round.target_p[k];
      total += round.target_p[k];
      if (options.track_rules && round.target_segment[k] != 0)
        chain.moves.push_back(typename AbsorbingChain<Scalar>::Move{j, round.target_segment[k], round.target_p[k]});
    }
    chain.move_begin.push_back(static_cast<std::int64_t>(chain.moves.size()));
    for (const auto& [j, p] : row) {
      chain.transitions.index.push_back(j);
      chain.transitions.value.push_back(p);
    }
    chain.transitions.begin.push_back(static_cast<std::int64_t>(chain.transitions.value.size()));

    // Success per terminal state (the segments merged), and with its moves when tracked.
    Scalar success(0);
    std::map<StateId, Scalar> by_terminal;
    for (const auto& e : round.success) {
      if (!is_positive(e.p)) continue;
      by_terminal[e.state] += e.p;
      success += e.p;
      if (options.track_rules) chain.successes.push_back(e);
    }
    for (const auto& [t, p] : by_terminal) {
      chain.success_at.index.push_back(t);
      chain.success_at.value.push_back(p);
    }
    chain.success_at.begin.push_back(static_cast<std::int64_t>(chain.success_at.value.size()));
    chain.success_begin.push_back(static_cast<std::int64_t>(chain.successes.size()));
    for (const auto& [t, p] : round.entries) {
      if (!is_positive(p)) continue;
      chain.entries.index.push_back(t);
      chain.entries.value.push_back(p);
    }
    chain.entries.begin.push_back(static_cast<std::int64_t>(chain.entries.value.size()));
    for (const auto& f : round.failures)
      if (is_positive(f.p)) chain.failure_sources.push_back(f);
    chain.failure_begin.push_back(static_cast<std::int64_t>(chain.failure_sources.size()));

    Scalar failure = is_positive(round.failure) ? round.failure : Scalar(0);
    chain.to_success.push_back(success);
    chain.to_failure.push_back(failure);
    total += success;
    total += failure;
    check_row_sum(model, model.robots, total, "chain state " + describe_state(model, chain, i));
  }
  chain.kernel = kernel.stats();
  if (options.track_rules) chain.segments = kernel.segments().all();
  chain.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return chain;
}

template AbsorbingChain<double> build_chain<double>(const Model&, const BuildOptions&);
template AbsorbingChain<mpq_class> build_chain<mpq_class>(const Model&, const BuildOptions&);
template AbsorbingChain<Dual> build_chain<Dual>(const Model&, const BuildOptions&);
template AbsorbingChain<Interval> build_chain<Interval>(const Model&, const BuildOptions&);
template AbsorbingChain<RatFun> build_chain<RatFun>(const Model&, const BuildOptions&);
template std::string describe_state<double>(const Model&, const AbsorbingChain<double>&, int);
template std::string describe_state<mpq_class>(const Model&, const AbsorbingChain<mpq_class>&, int);
template std::string describe_state<RatFun>(const Model&, const AbsorbingChain<RatFun>&, int);

}  // namespace mrsc
