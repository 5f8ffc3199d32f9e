// Compiles task + controller + N robots into the absorbing chain of docs/exact-analysis.md by
// breadth-first exploration from the initial state, one RoundKernel call per reachable state.
#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/chain/CountPacking.hpp"
#include "mrsc/verifier/chain/Dual.hpp"
#include "mrsc/verifier/chain/Interval.hpp"
#include "mrsc/verifier/chain/RatFun.hpp"
#include "mrsc/util/FlatKeyMap.hpp"
#include "mrsc/util/WorkerPool.hpp"

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>
#include <type_traits>

namespace mrsc {
namespace {

// The kernel's own check that a round's distribution is a distribution.
// `where` names the chain state; it is only called when the check fails (a description per state
// cost more than the rest of the builder's bookkeeping).
using Where = std::function<std::string()>;

void check_row_sum(const Model& model, int robots, double sum, const Where& where) {
  double tol = 1e-9 * (robots + 1.0) + 1e-12;  // the reader allows 1e-9 per distribution
  if (!(std::fabs(sum - 1.0) <= tol)) {
    std::ostringstream o;
    o.precision(17);
    o << "internal check failed: one round from " << where() << " has total probability " << sum
      << " instead of 1 (model " << model.file << "); please report this";
    throw AnalysisError(o.str());
  }
}
void check_row_sum(const Model& model, int, const mpq_class& sum, const Where& where) {
  if (sum != 1)
    throw AnalysisError("internal check failed: one round from " + where() + " has exact total probability " + sum.get_str() +
                        " instead of 1 (model " + model.file + "); please report this");
}

void check_row_sum(const Model& model, int robots, const Dual& sum, const Where& where) {
  check_row_sum(model, robots, sum.v, where);
  for (double g : sum.d)
    if (!(std::fabs(g) <= 1e-9 * (robots + 1.0)))
      throw AnalysisError("internal check failed: the derivatives of one round from " + where() + " do not sum to 0; please report this");
}

// An interval round must contain a distribution: its enclosure of the total contains 1 (within the
// reader's tolerance, as for doubles).
void check_row_sum(const Model& model, int robots, const Interval& sum, const Where& where) {
  const double tol = 1e-9 * (robots + 1.0) + 1e-12;
  if (!(sum.lo <= 1.0 + tol && sum.hi >= 1.0 - tol)) {
    std::ostringstream o;
    o.precision(17);
    o << "internal check failed: one round from " << where() << " has total probability in [" << sum.lo << ", " << sum.hi
      << "], which does not contain 1 (model " << model.file << "); please report this";
    throw AnalysisError(o.str());
  }
}

// A parametric round sums to the constant function 1, exactly.
void check_row_sum(const Model& model, int, const RatFun& sum, const Where& where) {
  if (!(sum == RatFun(1)))
    throw AnalysisError("internal check failed: one round from " + where() + " has total probability " + sum.sympy() +
                        " instead of 1 (model " + model.file + "); please report this");
}

// Bytes of one probability in the chain, heap included (MemoryBudget.hpp): rationals of a real chain
// carry a few limbs in numerator and denominator; a Dual its derivative vector.
std::uint64_t scalar_bytes(const double*, std::size_t) { return sizeof(double); }
std::uint64_t scalar_bytes(const mpq_class*, std::size_t) { return sizeof(mpq_class) + 4 * sizeof(mp_limb_t); }
std::uint64_t scalar_bytes(const Dual*, std::size_t parameters) { return sizeof(Dual) + 8 * parameters; }
std::uint64_t scalar_bytes(const Interval*, std::size_t) { return sizeof(Interval); }
std::uint64_t scalar_bytes(const RatFun*, std::size_t) { return sizeof(RatFun) + 4 * sizeof(mp_limb_t) + 256; }  // a guess: GiNaC trees

// A kernel's in-round --max-states guard, thrown out of its round (set_guard) and turned into the
// builder's message when the builder reaches that state.
struct GuardHit {
  StateId state;
  std::uint64_t found;
};

// One state's round, computed ahead of its commit (maybe by another thread), with its error if any.
template <class Scalar>
struct PendingRound {
  RoundDistribution<Scalar> round;
  std::optional<GuardHit> guard;
  std::exception_ptr error;
  // With tracked moves (--explain, query): the round's segment ids are its kernel's, numbered in the
  // order that kernel met them. The moves of each id it uses are copied here, by the thread that
  // computed it (the kernel goes on to the next round meanwhile), for the commit to number anew.
  std::vector<int> segment_ids;                     // sorted, distinct, nonzero
  std::vector<std::vector<PathStep>> segment_steps;  // the moves of each
  std::vector<int> chain_ids;                        // the chain's id of each, 0 until the commit needs it

  void compute(RoundKernel<Scalar>& kernel, StateId s, const std::uint32_t* n) {
    guard.reset();
    error = nullptr;
    try {
      kernel.round(s, n, round);
      if (kernel.segments().enabled()) copy_segments(kernel.segments());
    } catch (const GuardHit& g) {
      guard = g;
    } catch (...) {
      error = std::current_exception();
    }
  }
  void copy_segments(const SegmentTable& table) {
    segment_ids.clear();
    for (int id : round.target_segment) segment_ids.push_back(id);
    for (const auto& e : round.success) segment_ids.push_back(e.segment);
    for (const auto& f : round.failures) segment_ids.push_back(f.segment);
    std::sort(segment_ids.begin(), segment_ids.end());
    segment_ids.erase(std::unique(segment_ids.begin(), segment_ids.end()), segment_ids.end());
    if (!segment_ids.empty() && segment_ids.front() == 0) segment_ids.erase(segment_ids.begin());
    segment_steps.resize(segment_ids.size());
    for (std::size_t k = 0; k < segment_ids.size(); ++k) segment_steps[k] = table.steps(segment_ids[k]);
    chain_ids.assign(segment_ids.size(), 0);
  }
  // The chain's id of this round's segment `id` (0 stays 0), added to `chain` the first time.
  int chain_segment(int id, SegmentTable& chain) {
    if (id == 0) return 0;
    const std::size_t k = static_cast<std::size_t>(std::lower_bound(segment_ids.begin(), segment_ids.end(), id) - segment_ids.begin());
    if (k == segment_ids.size() || segment_ids[k] != id)
      throw AnalysisError("internal check failed: a round uses a segment of moves it did not copy; please report this");
    if (chain_ids[k] == 0) chain_ids[k] = chain.add(segment_steps[k]);
    return chain_ids[k];
  }
  std::uint64_t bytes() const {
    return round.size() * (sizeof(Scalar) + sizeof(StateId) + 8 + 4 * static_cast<std::uint64_t>(round.classes)) +
           round.success.size() * sizeof(RoundEnd<Scalar>) + round.entries.size() * sizeof(round.entries[0]);
  }
  // What its buffers hold on to (a slot keeps the capacity of the biggest round it has seen).
  std::uint64_t capacity_bytes() const {
    return 4 * (round.target_state.capacity() + round.target_segment.capacity() + round.target_sent.capacity() +
                round.target_counts.capacity()) +
           sizeof(Scalar) * round.target_p.capacity() + sizeof(RoundEnd<Scalar>) * round.success.capacity() +
           sizeof(round.entries[0]) * round.entries.capacity() + sizeof(FailureSource<Scalar>) * round.failures.capacity();
  }
};

constexpr std::uint64_t kBatchBytes = 512u << 10;  // round distributions held at a time, about
constexpr std::uint64_t kMaxBatch = 1024;         // states per batch at most
constexpr std::size_t kTrimAboveBytes = 32u << 20;  // free heap after a shared build worth giving back

// The threads that compute rounds. Rational functions stay on one thread (GiNaC is not thread-safe).
template <class Scalar>
int build_threads(const BuildOptions& options, const Scalar*) {
  if (std::is_same_v<Scalar, RatFun>) return 1;
  int t = options.threads;
  if (t <= 0) t = hardware_threads();
  return std::clamp(t, 1, 256);
}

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
  if (options.track_sent.size() > 16)
    throw LimitError("the chain can record at most 16 messages for sent(c); " + std::to_string(options.track_sent.size()) + " were asked for");
  const bool track_sent = !options.track_sent.empty();
  const int threads = build_threads(options, static_cast<const Scalar*>(nullptr));
  // One kernel per thread (its caches are its own); kernels[0] is the main thread's, the helpers'
  // are made when the first batch is shared (a small chain never pays for them).
  std::vector<std::unique_ptr<RoundKernel<Scalar>>> kernels;
  auto add_kernel = [&] {
    kernels.push_back(
        std::make_unique<RoundKernel<Scalar>>(model, options.track_rules, options.iid_path, options.parameters, options.world));
    if (track_sent) kernels.back()->track_messages(options.track_sent);
  };
  add_kernel();
  RoundKernel<Scalar>& kernel = *kernels[0];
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
  // (task state, [messages sent,] counts packed) -> chain state + 1. Packed, a key of 10 robots in
  // 8 classes is 2 words instead of 9: the index is looked up once per transition of every row.
  FlatKeyMap<int> index;
  CountPacking packing;  // set for the robots of the initial state, below
  std::uint32_t most = 0;  // the most robots a class can hold: what the packing has room for
  const std::size_t head = track_sent ? 2 : 1;
  std::vector<std::uint32_t> key, canonical(M);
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
  // segments of moves merged), so each one it counts is a chain state of its own. A kernel that
  // finds too many throws GuardHit out of its round; the message is made when the builder reaches
  // that state, from what the chain holds then, so it is the same for any number of threads.
  auto set_guard = [&](RoundKernel<Scalar>& k) {
    k.set_guard(options.stop, options.max_states, lumping.trivial() ? nullptr : &lumping,
                [](StateId s, std::uint64_t found) { throw GuardHit{s, found}; });
  };
  set_guard(kernel);

  auto intern = [&](StateId s, const std::uint32_t* n, std::uint32_t sent) -> int {
    key[0] = static_cast<std::uint32_t>(s);
    if (track_sent) key[1] = sent;
    lumping.canonicalize(s, n, canonical.data(), M);
    for (std::uint32_t c : canonical)
      if (c > most)
        throw AnalysisError("internal check failed: a round leads to " + std::to_string(c) + " robots in one class, more than the " +
                            std::to_string(most) + " of the initial state (model " + model.file + "); please report this");
    packing.pack(canonical.data(), key.data() + head);
    int& slot = index[key];
    if (slot == 0) {
      if (static_cast<std::uint64_t>(chain.size()) >= options.max_states) too_many(std::nullopt, 0);
      slot = chain.size() + 1;
      chain.task_state.push_back(s);
      if (track_sent) chain.sent.push_back(sent);
      chain.counts.insert(chain.counts.end(), canonical.begin(), canonical.end());
      ++per_task_state[static_cast<std::size_t>(s)];
    }
    return slot - 1;
  };

  std::vector<std::uint32_t> initial(M, 0u);
  const std::vector<std::uint32_t> initial_roles = world.initial_roles();
  for (RoleId r = 0; r < chain.roles; ++r)
    initial[static_cast<std::size_t>(r * chain.istates + model.controller->initial)] = initial_roles[static_cast<std::size_t>(r)];
  for (std::uint32_t c : initial) most += c;
  packing.set(M, most);
  key.assign(head + packing.words, 0u);
  chain.initial = intern(model.task.start, initial.data(), 0u);

  const std::uint64_t bytes_per_p =
      scalar_bytes(static_cast<const Scalar*>(nullptr), options.parameters ? static_cast<std::size_t>(options.parameters->count) : 0);
  // The checks before each state is explored, in state order whatever the threads.
  auto before_state = [&](int i) {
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
  };

  int current = 0;  // the state being committed, for the row check's message
  const Where where = [&] { return "chain state " + describe_state(model, chain, current); };
  // Reused between states: (chain index, target) and (terminal, success entry), sorted to merge
  // equal indices in target order, as the std::map of each row did (the same sums, bit for bit).
  std::vector<std::pair<int, std::uint32_t>> row;
  std::vector<std::pair<StateId, std::uint32_t>> by_terminal;
  // The chain's segments of moves (track_rules), numbered in the order the commits meet them, so
  // the same on any number of threads (PendingRound::chain_segment).
  SegmentTable segments(options.track_rules);
  // Appends state i's row from its round distribution: targets interned in target order.
  auto commit = [&](int i, PendingRound<Scalar>& pending) {
    const RoundDistribution<Scalar>& round = pending.round;
    auto chain_segment = [&](int id) { return pending.chain_segment(id, segments); };
    Scalar total(0);
    row.clear();
    for (std::size_t k = 0; k < round.size(); ++k) {
      if (!is_positive(round.target_p[k])) continue;
      int j = intern(round.target_state[k], &round.target_counts[k * M], round.target_sent[k]);
      row.emplace_back(j, static_cast<std::uint32_t>(k));
      total += round.target_p[k];
      if (options.track_rules && round.target_segment[k] != 0)
        chain.moves.push_back(typename AbsorbingChain<Scalar>::Move{j, chain_segment(round.target_segment[k]), round.target_p[k]});
    }
    chain.move_begin.push_back(static_cast<std::int64_t>(chain.moves.size()));
    if (!std::is_sorted(row.begin(), row.end())) std::sort(row.begin(), row.end());
    for (std::size_t a = 0; a < row.size();) {
      const int j = row[a].first;
      Scalar p{};
      for (; a < row.size() && row[a].first == j; ++a) p += round.target_p[row[a].second];
      chain.transitions.index.push_back(j);
      chain.transitions.value.push_back(std::move(p));
    }
    chain.transitions.begin.push_back(static_cast<std::int64_t>(chain.transitions.value.size()));

    // Success per terminal state (the segments merged), and with its moves when tracked.
    Scalar success(0);
    by_terminal.clear();
    for (std::size_t e = 0; e < round.success.size(); ++e) {
      if (!is_positive(round.success[e].p)) continue;
      by_terminal.emplace_back(round.success[e].state, static_cast<std::uint32_t>(e));
      success += round.success[e].p;
      if (options.track_rules) {
        chain.successes.push_back(round.success[e]);
        chain.successes.back().segment = chain_segment(round.success[e].segment);
      }
    }
    if (!std::is_sorted(by_terminal.begin(), by_terminal.end())) std::sort(by_terminal.begin(), by_terminal.end());
    for (std::size_t a = 0; a < by_terminal.size();) {
      const StateId t = by_terminal[a].first;
      Scalar p{};
      for (; a < by_terminal.size() && by_terminal[a].first == t; ++a) p += round.success[by_terminal[a].second].p;
      chain.success_at.index.push_back(t);
      chain.success_at.value.push_back(std::move(p));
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
      if (is_positive(f.p)) {
        chain.failure_sources.push_back(f);
        if (options.track_rules) chain.failure_sources.back().segment = chain_segment(f.segment);
      }
    chain.failure_begin.push_back(static_cast<std::int64_t>(chain.failure_sources.size()));

    Scalar failure = is_positive(round.failure) ? round.failure : Scalar(0);
    chain.to_success.push_back(success);
    chain.to_failure.push_back(failure);
    total += success;
    total += failure;
    current = i;
    check_row_sum(model, model.robots, total, where);
  };

  // States are appended while exploring: breadth first. Until the rounds are worth sharing, one at a
  // time; then in batches [first, end) computed by `threads` kernels (each state by whichever is
  // free) and committed strictly in state order, so the numbering and every value are those of one
  // thread. While this thread commits a batch, the helpers already compute the next one, whose
  // states are known (the breadth-first frontier is wide); their inputs are copied, as the commit
  // appends to the chain. An error of a round is kept with its state and thrown when the commit
  // reaches it.
  struct Batch {
    int first = 0, end = 0;
    std::vector<StateId> state;
    std::vector<std::uint32_t> counts;
    std::vector<PendingRound<Scalar>> rounds;
    int size() const { return end - first; }
  };
  Batch cur, ahead;
  PendingRound<Scalar> single;
  std::uint64_t round_bytes = 0, rounds_done = 0;  // for the batch size
  double alone_seconds = 0.0;                       // the rounds computed one at a time, and their time
  std::uint64_t alone = 0;
  bool shared = false;                              // batches are shared by the threads from then on
  const ParameterBox* box = current_parameter_box();  // Interval chains: the helpers' box too
  // About kBatchBytes of round distributions at a time (the memory of a batch), at least two
  // states per thread so that they share the batch.
  auto batch_end = [&](int from) {
    const std::uint64_t avg = rounds_done ? round_bytes / rounds_done + 1 : 1;
    const std::uint64_t want = std::clamp<std::uint64_t>(kBatchBytes / avg, 2 * static_cast<std::uint64_t>(threads), kMaxBatch);
    return static_cast<int>(std::min<std::uint64_t>(static_cast<std::uint64_t>(chain.size()), static_cast<std::uint64_t>(from) + want));
  };
  auto fill = [&](Batch& b, int first, int end) {
    b.first = first;
    b.end = end;
    b.state.assign(chain.task_state.begin() + first, chain.task_state.begin() + end);
    b.counts.assign(chain.counts.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(first) * M),
                    chain.counts.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(end) * M));
    if (b.rounds.size() < static_cast<std::size_t>(b.size())) b.rounds.resize(static_cast<std::size_t>(b.size()));
  };
  auto compute = [](Batch& b, std::atomic<int>& next, RoundKernel<Scalar>& k, std::size_t classes) {
    for (int x; (x = next.fetch_add(1)) < b.size();)
      b.rounds[static_cast<std::size_t>(x)].compute(k, b.state[static_cast<std::size_t>(x)], &b.counts[static_cast<std::size_t>(x) * classes]);
  };
  // The helpers compute b (from next on) on parked threads (WorkerPool: a thread started and joined
  // per batch cost 30-130 µs, a hundred times at 10 robots); this thread joins in through compute().
  // The JobGroup joins them when it goes, also on an error (the helpers catch their rounds' errors).
  auto start_helpers = [&](JobGroup& pool, Batch& b, std::atomic<int>& next, int helpers) {
    for (int t = 1; t <= helpers; ++t)
      pool.launch([&, t] {
        BoxScope scope(box);
        compute(b, next, *kernels[static_cast<std::size_t>(t)], M);
      });
  };
  // checked: before_state(i) already ran (one thread: before the round, as the checks always came).
  auto commit_pending = [&](int i, PendingRound<Scalar>& r, int batch, bool checked = false) {
    if (!checked) before_state(i);
    if (r.guard) too_many(r.guard->state, r.guard->found);
    if (r.error) std::rethrow_exception(r.error);
    commit(i, r);
    round_bytes += r.bytes();
    ++rounds_done;
    // Every slot would end up holding the biggest round it met (a batch of them, tens of MB at
    // 12 robots): a slot holding more than twice its share of the batch lets it go.
    if (batch > 1 && r.capacity_bytes() > 2 * kBatchBytes / static_cast<std::uint64_t>(batch)) r.round = RoundDistribution<Scalar>{};
  };
  for (int i = 0; i < chain.size();) {
    if (!shared && threads > 1) {
      // Shared only once a batch's rounds take long enough (a millisecond, by the rounds so far)
      // to be worth starting threads for: chains of a few dozen states stay on one thread.
      const int end = batch_end(i);
      const bool worth = options.share_after_seconds <= 0 ||
                         (alone >= 8 && alone_seconds / static_cast<double>(alone) * (end - i) > options.share_after_seconds);
      if (worth && end - i >= 2) {
        shared = true;
        while (static_cast<int>(kernels.size()) < threads) {
          add_kernel();
          set_guard(*kernels.back());
        }
      }
    }
    if (!shared) {
      // The checks first, then the round: a stop inside a round that takes hours says so ("inside
      // one round"), rather than being found by the next state's check once the round gave up.
      before_state(i);
      const auto started = std::chrono::steady_clock::now();
      single.compute(kernel, chain.task_state[static_cast<std::size_t>(i)], chain.counts_of(i));
      alone_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      ++alone;
      commit_pending(i, single, 1, true);
      ++i;
      continue;
    }
    if (cur.size() == 0) {  // nothing computed ahead: a batch now, on every thread
      fill(cur, i, batch_end(i));
      std::atomic<int> next{0};
      JobGroup pool;
      start_helpers(pool, cur, next, std::min(threads, cur.size()) - 1);
      compute(cur, next, kernel, M);
    }  // joined
    fill(ahead, cur.end, batch_end(cur.end));  // maybe empty: the frontier is all in cur
    {
      std::atomic<int> next{0};
      JobGroup pool;
      start_helpers(pool, ahead, next, std::min(threads - 1, ahead.size()));
      // On an error the helpers take no more states (then they are joined, before the unwinding goes on).
      struct StopHelpers {
        std::atomic<int>& next;
        int end;
        ~StopHelpers() { next.store(end); }
      } stop_helpers{next, ahead.size()};
      for (int x = cur.first; x < cur.end; ++x) commit_pending(x, cur.rounds[static_cast<std::size_t>(x - cur.first)], cur.size());
      compute(ahead, next, kernel, M);
    }  // joined
    i = cur.end;
    std::swap(cur, ahead);
  }
  for (const auto& k : kernels) {
    chain.kernel.iid_rounds += k->stats().iid_rounds;
    chain.kernel.multinomial_rounds += k->stats().multinomial_rounds;
    chain.kernel.compositions += k->stats().compositions;
  }
  if (options.track_rules) chain.segments = segments.all();
  if (shared) {
    // The helpers' kernels and rounds were allocated on their threads, in malloc arenas of their
    // own, which the solver after the build would not reuse: give that memory back to the system
    // when there is much of it (the multi-foraging chain's helpers leave about 116 MB free: peak
    // 333 MB with the trim, 362-370 MB without). Not for a few MB (Task 1 at 12 robots leaves 4):
    // the trim also returns the main arena's free pages, which the solve would have reused, and
    // its first touches of fresh pages then cost it 2-3 ms of 12 at 10 robots (docs/performance.md).
    cur = Batch{};
    ahead = Batch{};
    kernels.resize(1);
#ifdef __GLIBC__
    if (mallinfo2().fordblks > kTrimAboveBytes) malloc_trim(0);
#endif
  }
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
