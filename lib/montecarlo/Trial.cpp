// The inner loop of the Monte Carlo engine: one round is steps 1-6 of docs/semantics.md
// (observe, update internal state, communicate, act, apply in a random order).
#include "mrsc/montecarlo/Trial.hpp"

#include "mrsc/montecarlo/Random.hpp"
#include "mrsc/model/Errors.hpp"

#include <algorithm>
#include <string>
#include <utility>

namespace mrsc::mc {
namespace {

// Step 1: one robot's observation, ⊥ included, from the state's alias table.
inline std::int32_t observe(Xoshiro256& rng, const CompiledModel::AliasCell* cells, std::uint32_t count) {
  return draw(rng, cells, count);  // a certain observation needs no draw
}

// Step 2: the first matching IState rule (on the pre-update m) that fires; m kept if none does.
inline std::int32_t update(Xoshiro256& rng, const CompiledModel& c, std::int32_t x, std::int32_t m) {
  const auto* rule = c.istate.data() + c.istate_begin[static_cast<std::size_t>(x)];
  const auto* end = c.istate.data() + c.istate_begin[static_cast<std::size_t>(x) + 1];
  for (; rule != end; ++rule)
    if ((rule->in == kAnyIState || rule->in == m) && rng.bernoulli(rule->p)) return rule->to;
  return m;
}

// Step 3: the message of the first Comm rule on x that fires, as a bit; 0 for none.
inline std::uint64_t send(Xoshiro256& rng, const CompiledModel& c, std::int32_t x) {
  const auto* rule = c.comm.data() + c.comm_begin[static_cast<std::size_t>(x)];
  const auto* end = c.comm.data() + c.comm_begin[static_cast<std::size_t>(x) + 1];
  for (; rule != end; ++rule)
    if (rng.bernoulli(rule->p)) return rule->bit;
  return 0;
}

// Step 4: the action of the first matching Act rule that fires; -1 for the competency action.
inline std::int32_t choose(Xoshiro256& rng, const CompiledModel& c, std::int32_t x, std::int32_t m, std::uint64_t cr) {
  const auto* rule = c.act.data() + c.act_begin[static_cast<std::size_t>(x)];
  const auto* end = c.act.data() + c.act_begin[static_cast<std::size_t>(x) + 1];
  for (; rule != end; ++rule)
    if ((rule->in == kAnyIState || rule->in == m) && (rule->needs & ~cr) == 0 && rng.bernoulli(rule->p))
      return rule->action;
  return -1;
}

// Step 5, one action: an outcome code drawn from P(s_cur, a, .) (the unlisted policy included,
// a table of one cell), found by the direct (s, a) index.
inline std::int32_t apply(Xoshiro256& rng, const CompiledModel& c, StateId s, std::int32_t a) {
  const CompiledModel::Effect& e = c.effect(s, a);
  return draw(rng, c.outcome_alias.data() + e.first, e.count);
}

}  // namespace

std::string_view outcome_name(TrialOutcome outcome) {
  switch (outcome) {
    case TrialOutcome::Success: return "success";
    case TrialOutcome::Failure: return "failure";
    case TrialOutcome::Timeout: return "timeout";
  }
  return "?";
}

TrialRunner::TrialRunner(const CompiledModel& model)
    : model_(&model),
      istate_(static_cast<std::size_t>(model.robots)),
      obs_(static_cast<std::size_t>(model.robots)),
      acts_(static_cast<std::size_t>(model.robots)),
      waiting_(static_cast<std::size_t>(model.robots)),
      act_tables_(model),
      reached_mark_(static_cast<std::size_t>(model.state_count), 0) {
  if (model.roles_matter && !model.world) throw InputError("the compiled model has no world functions");
  reached_.reserve(static_cast<std::size_t>(model.state_count));
}

inline __attribute__((always_inline)) void TrialRunner::reach(StateId s) {
  std::uint32_t& mark = reached_mark_[static_cast<std::size_t>(s)];
  if (mark != mark_) {
    mark = mark_;
    reached_.push_back(s);  // within the reserved capacity: each state is reached once per trial
  }
}

// Forgets the states reached by the last trial: a new mark (the marks are cleared once in 2^32 trials).
inline __attribute__((always_inline)) void TrialRunner::new_trial() {
  if (++mark_ == 0) {
    std::fill(reached_mark_.begin(), reached_mark_.end(), 0);
    mark_ = 1;
  }
  reached_.clear();
}

inline void TrialRunner::use_seed(std::uint64_t seed) {
  if (seed != seed_ || seed_word_ == 0) {
    seed_ = seed;
    seed_word_ = seed_word(seed);
  }
}

// A trial's Summary into the counts (the states it reached are counted apart).
static inline __attribute__((always_inline)) void count_summary(TrialCounts& c, const TrialRunner::Summary& s) {
  ++c.trials;
  c.rounds_simulated += static_cast<std::uint64_t>(s.rounds_simulated);
  switch (s.outcome) {
    case TrialOutcome::Success:
      ++c.successes;
      ++c.ended_in[static_cast<std::size_t>(s.terminal)];
      break;
    case TrialOutcome::Failure: ++c.failures; break;
    case TrialOutcome::Timeout:
      ++c.timeouts;
      if (s.stuck) ++c.stuck;
      break;
  }
  if (s.outcome != TrialOutcome::Timeout) {
    ++c.ended;
    const auto r = static_cast<u128>(s.rounds);
    c.rounds_sum += r;
    c.rounds_squares += r * r;
  }
}

void add_trial(TrialCounts& c, const TrialRunner::Summary& s, const std::vector<StateId>& reached) {
  count_summary(c, s);
  for (StateId u : reached) ++c.reached[static_cast<std::size_t>(u)];
}

std::uint64_t TrialRunner::run_block(std::uint64_t seed, std::uint64_t first, std::uint64_t last, int max_rounds, TrialCounts& counts,
                                     const std::atomic<bool>* stop) {
  const CompiledModel& c = *model_;
  if (c.folded && !c.roles_matter && !c.terminal[static_cast<std::size_t>(c.start)]) {
    use_seed(seed);
    return c.deferred.empty() ? run_folded<false, true>(first, last, max_rounds, &counts, nullptr, stop)
                              : run_folded<true, true>(first, last, max_rounds, &counts, nullptr, stop);
  }
  std::uint64_t i = first;
  for (; i < last; ++i) {
    if (stop && stop->load(std::memory_order_relaxed)) break;
    add_trial(counts, run(seed, i, max_rounds), reached_);
  }
  return i - first;
}

TrialRunner::Summary TrialRunner::run(std::uint64_t seed, std::uint64_t trial, int max_rounds, RoundObserver* observer, bool free_run) {
  if (model_->roles_matter) return run_population(seed, trial, max_rounds, observer, free_run);
  const CompiledModel& c = *model_;
  use_seed(seed);
  if (c.folded && !c.terminal[static_cast<std::size_t>(c.start)]) {
    Summary summary;
    if (c.deferred.empty())
      run_folded<false, false>(trial, trial + 1, max_rounds, nullptr, &summary, nullptr);
    else
      run_folded<true, false>(trial, trial + 1, max_rounds, nullptr, &summary, nullptr);
    return summary;
  }
  new_trial();
  StateId s = c.start;
  reach(s);
  if (c.terminal[static_cast<std::size_t>(s)]) return {TrialOutcome::Success, 0, s, false, 0};
  std::fill(istate_.begin(), istate_.end(), c.initial_istate);
  Xoshiro256 rng = trial_stream_of_word(seed_word_, trial);
  const int n = c.robots;

  for (int round = 1; round <= max_rounds; ++round) {
    if (c.dead[static_cast<std::size_t>(s)]) return {TrialOutcome::Timeout, max_rounds, -1, true, round - 1};
    const auto* cells = c.alias.data() + c.alias_begin[static_cast<std::size_t>(s)];
    const std::uint32_t cell_count = c.alias_begin[static_cast<std::size_t>(s) + 1] - c.alias_begin[static_cast<std::size_t>(s)];
    int acting = 0;
    if (!c.messages_matter) {
      // No Act rule reads Cr, so each robot's steps 1, 2 and 4 can run in one pass (step 3 has no effect).
      for (int r = 0; r < n; ++r) {
        const std::int32_t x = observe(rng, cells, cell_count);
        if (x == kNoObservation) continue;
        const std::int32_t m = update(rng, c, x, istate_[static_cast<std::size_t>(r)]);
        istate_[static_cast<std::size_t>(r)] = m;
        const std::int32_t a = choose(rng, c, x, m, 0);
        if (a >= 0) acts_[static_cast<std::size_t>(acting++)] = a;
      }
    } else {
      std::uint64_t cr = 0;  // Cr: every message sent this round, received by everyone
      for (int r = 0; r < n; ++r) {
        const std::int32_t x = observe(rng, cells, cell_count);
        obs_[static_cast<std::size_t>(r)] = x;
        if (x == kNoObservation) continue;
        istate_[static_cast<std::size_t>(r)] = update(rng, c, x, istate_[static_cast<std::size_t>(r)]);
        cr |= send(rng, c, x);
      }
      for (int r = 0; r < n; ++r) {
        const std::int32_t x = obs_[static_cast<std::size_t>(r)];
        if (x == kNoObservation) continue;
        const std::int32_t a = choose(rng, c, x, istate_[static_cast<std::size_t>(r)], cr);
        if (a >= 0) acts_[static_cast<std::size_t>(acting++)] = a;
      }
    }
    // Step 5: a uniformly random order, drawn one position at a time (Fisher-Yates), so that the
    // draws stop as soon as the trial ends.
    for (int i = 0; i < acting; ++i) {
      if (acting - i > 1) {
        const int j = i + static_cast<int>(rng.below(static_cast<std::uint32_t>(acting - i)));
        std::swap(acts_[static_cast<std::size_t>(i)], acts_[static_cast<std::size_t>(j)]);
      }
      const std::int32_t code = apply(rng, c, s, acts_[static_cast<std::size_t>(i)]);
      if (code == kOutcomeStay) continue;
      if (code == kOutcomeFail) return {TrialOutcome::Failure, round, -1, false, round};
      s = code;
      reach(s);
      if (c.terminal[static_cast<std::size_t>(s)]) return {TrialOutcome::Success, round, s, false, round};
    }
  }
  return {TrialOutcome::Timeout, max_rounds, -1, false, max_rounds};
}

// Folded trials (CompiledModel::folded) from a start state that is not terminal: the rounds of run()
// with every table read through local pointers, which the compiler may keep in registers across the
// trials of a block. `Waits`: the model has deferred contexts (some step 4 reads Cr); without them
// the loop keeps no list. `Count`: each trial goes into *counts, a state reached counted when first
// reached (no list to walk afterwards); else the last trial's Summary and reached() are kept.
template <bool Waits, bool Count>
std::uint64_t TrialRunner::run_folded(std::uint64_t first, std::uint64_t last, int max_rounds, TrialCounts* counts, Summary* summary,
                                      const std::atomic<bool>* stop) {
  const CompiledModel& c = *model_;
  const int n = c.robots;
  const auto M = static_cast<std::size_t>(c.istate_count);
  const std::uint32_t* const round_begin = c.round_begin.data();
  const CompiledModel::AliasCell* const round_alias = c.round_alias.data();
  const CompiledModel::RoundOutcome* const outcomes = c.round_outcomes.data();
  const char* const dead = c.dead.data();
  const char* const terminal = c.terminal.data();
  // Step 5's tables: P(s, a, .) through the direct (s, a) index when there is one.
  const std::uint32_t* const effect_index = c.effect_index.empty() ? nullptr : c.effect_index.data();
  const CompiledModel::Effect* const effects = c.effects.data();
  const CompiledModel::AliasCell* const outcome_alias = c.outcome_alias.data();
  const auto A = static_cast<std::size_t>(c.action_count);
  std::int32_t* const istate = istate_.data();
  std::int32_t* const acts = acts_.data();
  std::int32_t* const waiting_on = waiting_.data();
  std::uint32_t* const marks = reached_mark_.data();
  std::uint64_t* const reached_count = Count ? counts->reached.data() : nullptr;
  const StateId start = c.start;
  const std::int32_t initial = c.initial_istate;
  const std::uint64_t word = seed_word_;

  std::uint64_t trial = first;
  for (; trial < last; ++trial) {
    if (Count && stop && stop->load(std::memory_order_relaxed)) break;
    new_trial();
    const std::uint32_t mark = mark_;
    // A state first reached by this trial: counted at once (Count) or listed.
    auto reach_state = [&](StateId u) __attribute__((always_inline)) {
      if (marks[u] != mark) {
        marks[u] = mark;
        if constexpr (Count)
          ++reached_count[u];
        else
          reached_.push_back(u);
      }
    };
    reach_state(start);
    for (int r = 0; r < n; ++r) istate[r] = initial;
    Xoshiro256 rng = trial_stream_of_word(word, trial);

    // The trial itself: returns its Summary (the early returns of run()).
    const Summary result = [&]() __attribute__((always_inline)) -> Summary {
      StateId s = start;
      if (dead[s]) return {TrialOutcome::Timeout, max_rounds, -1, true, 0};
      const std::uint32_t* tables = round_begin + static_cast<std::size_t>(s) * M;  // of (s, m) for each m
      for (int round = 1; round <= max_rounds; ++round) {
        // Each robot's steps 1-3, and step 4 unless it needs Cr, are one draw from its (s, m) table;
        // appends are unconditional writes with a counter that moves or not (no branch to mispredict).
        std::uint64_t cr = 0;
        int acting = 0, waiting = 0;
        for (int r = 0; r < n; ++r) {
          const auto m = static_cast<std::size_t>(istate[r]);
          const std::uint32_t b = tables[m];
          const CompiledModel::RoundOutcome& o = outcomes[draw(rng, round_alias + b, tables[m + 1] - b)];
          istate[r] = o.next;
          cr |= o.bit;
          acts[acting] = o.act;
          acting += o.act >= 0;
          if constexpr (Waits) {
            waiting_on[waiting] = CompiledModel::kDeferred - o.act;
            waiting += o.act <= CompiledModel::kDeferred;
          }
        }
        if (Waits && waiting > 0) {
          // Step 4 of the robots whose rules read Cr, in robot order, from the tables of this Cr.
          const std::uint32_t* begin = act_tables_.for_messages(cr);
          const CompiledModel::AliasCell* act_cells = act_tables_.cells();
          for (int i = 0; i < waiting; ++i) {
            const auto k = static_cast<std::size_t>(waiting_on[i]);
            const std::int32_t a = draw(rng, act_cells + begin[k], begin[k + 1] - begin[k]);
            acts[acting] = a;
            acting += a >= 0;
          }
        }
        // Step 5 as in run(): a uniformly random order, one position at a time.
        const StateId before = s;
        for (int i = 0; i < acting; ++i) {
          if (acting - i > 1) std::swap(acts[i], acts[i + static_cast<int>(rng.below(static_cast<std::uint32_t>(acting - i)))]);
          const CompiledModel::Effect& e =
              effect_index ? effects[effect_index[static_cast<std::size_t>(s) * A + static_cast<std::size_t>(acts[i])]] : c.effect(s, acts[i]);
          const std::int32_t code = draw(rng, outcome_alias + e.first, e.count);
          if (code == kOutcomeStay) continue;
          if (code == kOutcomeFail) return {TrialOutcome::Failure, round, -1, false, round};
          s = code;
          reach_state(s);
          if (terminal[s]) return {TrialOutcome::Success, round, s, false, round};
        }
        if (s != before) {
          // What run() finds at the start of the next round, if there is one.
          if (round < max_rounds && dead[s]) return {TrialOutcome::Timeout, max_rounds, -1, true, round};
          tables = round_begin + static_cast<std::size_t>(s) * M;
        }
      }
      return {TrialOutcome::Timeout, max_rounds, -1, false, max_rounds};
    }();
    if constexpr (Count)
      count_summary(*counts, result);
    else
      *summary = result;
  }
  return trial - first;
}

std::pair<std::uint32_t, std::uint32_t> TrialRunner::observation_table(StateId s, RoleId own) {
  const CompiledModel& c = *model_;
  key_.clear();
  key_.push_back(static_cast<std::uint32_t>(s));
  key_.push_back(static_cast<std::uint32_t>(own));
  key_.insert(key_.end(), role_counts_.begin(), role_counts_.end());
  std::uint64_t& slot = tables_[key_];
  if (slot == 0) {
    c.world->observe(s, role_counts_.data(), own, chances_);
    std::vector<double> weights;
    std::vector<std::int32_t> values;
    double observed = 0.0;
    for (const auto& ch : chances_) {
      weights.push_back(ch.p);
      values.push_back(ch.obs);
      observed += ch.p;
    }
    if (observed < 1.0) {
      weights.push_back(1.0 - observed);
      values.push_back(kNoObservation);
    }
    const auto first = static_cast<std::uint32_t>(cells_.size());
    build_alias(weights, values, cells_);
    slot = ((static_cast<std::uint64_t>(first) << 32) | (cells_.size() - first)) + 1;
  }
  return {static_cast<std::uint32_t>((slot - 1) >> 32), static_cast<std::uint32_t>((slot - 1) & 0xffffffffu)};
}

// The same round as run() where the roles matter: O per (role, counts) from the world, and each
// applied action asked of the world in the configuration it meets (docs/semantics.md, step 5).
TrialRunner::Summary TrialRunner::run_population(std::uint64_t seed, std::uint64_t trial, int max_rounds, RoundObserver* observer,
                                                 bool free_run) {
  const CompiledModel& c = *model_;
  new_trial();
  Xoshiro256 rng = trial_stream(seed, trial);
  StateId s = c.start;
  reach(s);
  if (c.terminal[static_cast<std::size_t>(s)] && !free_run) return {TrialOutcome::Success, 0, s, false, 0};
  const int n = c.robots;
  std::fill(istate_.begin(), istate_.end(), c.initial_istate);
  role_.resize(static_cast<std::size_t>(n));
  actor_.resize(static_cast<std::size_t>(n));
  role_counts_ = c.initial_roles;
  for (int r = 0, k = 0; r < c.roles; ++r)
    for (std::uint32_t j = 0; j < c.initial_roles[static_cast<std::size_t>(r)]; ++j) role_[static_cast<std::size_t>(k++)] = r;

  Summary verdict{TrialOutcome::Timeout, max_rounds, -1, false, max_rounds};
  bool ended = c.terminal[static_cast<std::size_t>(s)];
  if (ended) verdict = {TrialOutcome::Success, 0, s, false, 0};
  std::vector<std::pair<std::uint32_t, std::uint32_t>> table(static_cast<std::size_t>(c.roles));
  for (int round = 1; round <= max_rounds; ++round) {
    // Step 1 reads the configuration at the start of the round: one table per role present.
    for (int r = 0; r < c.roles; ++r)
      if (role_counts_[static_cast<std::size_t>(r)] > 0) table[static_cast<std::size_t>(r)] = observation_table(ended ? c.start : s, r);
    std::uint64_t cr = 0;
    for (int r = 0; r < n; ++r) {
      const auto& t = table[static_cast<std::size_t>(role_[static_cast<std::size_t>(r)])];
      const std::int32_t x = observe(rng, cells_.data() + t.first, t.second);
      obs_[static_cast<std::size_t>(r)] = x;
      if (x == kNoObservation) continue;
      istate_[static_cast<std::size_t>(r)] = update(rng, c, x, istate_[static_cast<std::size_t>(r)]);
      if (c.messages_matter) cr |= send(rng, c, x);
    }
    int acting = 0;
    for (int r = 0; r < n; ++r) {
      const std::int32_t x = obs_[static_cast<std::size_t>(r)];
      if (x == kNoObservation) continue;
      const std::int32_t a = choose(rng, c, x, istate_[static_cast<std::size_t>(r)], cr);
      if (a >= 0) {
        acts_[static_cast<std::size_t>(acting)] = a;
        actor_[static_cast<std::size_t>(acting++)] = r;
      }
    }
    // Step 5 in a uniformly random order (Fisher-Yates, one position at a time).
    for (int i = 0; i < acting; ++i) {
      if (acting - i > 1) {
        const int j = i + static_cast<int>(rng.below(static_cast<std::uint32_t>(acting - i)));
        std::swap(acts_[static_cast<std::size_t>(i)], acts_[static_cast<std::size_t>(j)]);
        std::swap(actor_[static_cast<std::size_t>(i)], actor_[static_cast<std::size_t>(j)]);
      }
      const auto robot = static_cast<std::size_t>(actor_[static_cast<std::size_t>(i)]);
      const RoleId own = role_[robot];
      c.world->apply(ended ? c.start : s, role_counts_.data(), own, acts_[static_cast<std::size_t>(i)], outcomes_);
      std::size_t pick = 0;
      if (outcomes_.size() > 1) {
        double total = 0.0;
        for (const auto& o : outcomes_) total += o.p;
        const double u = rng.uniform01() * total;
        double cumulative = 0.0;
        for (pick = 0; pick + 1 < outcomes_.size(); ++pick) {
          cumulative += outcomes_[pick].p;
          if (u < cumulative) break;
        }
      }
      const auto& o = outcomes_[pick];
      if (o.role != own) {
        --role_counts_[static_cast<std::size_t>(own)];
        ++role_counts_[static_cast<std::size_t>(o.role)];
        role_[robot] = o.role;
      }
      if (ended) continue;  // free run after the verdict: only the allocation moves on
      using K = ActionOutcome<double>::Kind;
      if (o.kind == K::Failure) {
        verdict = {TrialOutcome::Failure, round, -1, false, round};
        ended = true;
      } else if (o.kind == K::Move || o.kind == K::Success) {
        s = o.task;
        reach(s);
        if (o.kind == K::Success) {
          verdict = {TrialOutcome::Success, round, s, false, round};
          ended = true;
        }
      }
      if (ended && !free_run) return verdict;  // the round's remaining actions are discarded
    }
    if (observer) observer->after_round(round, s, role_counts_);
  }
  return verdict;
}

TrialRecord run_trial(const CompiledModel& model, std::uint64_t seed, std::uint64_t trial, int max_rounds) {
  if (max_rounds < 1) throw InputError("the round limit must be at least 1, got " + std::to_string(max_rounds));
  TrialRunner runner(model);
  const TrialRunner::Summary s = runner.run(seed, trial, max_rounds);
  TrialRecord r;
  r.outcome = s.outcome;
  r.rounds = s.rounds;
  if (s.outcome == TrialOutcome::Success) r.terminal = s.terminal;
  r.reached = runner.reached();
  r.stuck = s.stuck;
  return r;
}

TrialRecord run_trial(const Model& model, std::uint64_t seed, std::uint64_t trial, int max_rounds) {
  const CompiledModel compiled = compile(model);
  return run_trial(compiled, seed, trial, max_rounds);
}

}  // namespace mrsc::mc
