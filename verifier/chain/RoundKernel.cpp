// One round of docs/semantics.md from a chain state (s, n), exactly, without enumerating robots.
// Conditioning on the round's exact relevant message set S keeps every term non-negative.
//
// Why conditioning works (docs/exact-analysis.md, "Messages"): a robot's Act choice depends on Cr,
// which depends on all robots. For a fixed S, restrict each robot to outcomes whose relevant
// message lies in S (its acts computed with Cr = S) and track the union U of the messages sent;
// the configurations with U = S are exactly those where Cr = S, each with its true probability.
// Summing over all S gives the round's distribution. Robots in one internal state are i.i.d.
#include "mrsc/verifier/chain/RoundKernel.hpp"
#include "mrsc/verifier/chain/CountPacking.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/chain/Dual.hpp"
#include "mrsc/verifier/chain/Interval.hpp"
#include "mrsc/verifier/chain/RatFun.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <span>

namespace mrsc {
namespace {

constexpr std::uint64_t kMaxCompositions = 50'000'000;  // per class and round: a LimitError beyond

// Position of local message bit `local` among the set bits of S, i.e. its bit in the compressed mask.
std::uint32_t compressed_bit(std::uint32_t S, int local) {
  if (local < 0) return 0;
  std::uint32_t below = S & ((1u << local) - 1u);
  return 1u << __builtin_popcount(below);
}

}  // namespace

// Count vectors packed into few words (CountPacking), and the second pass's lookups (see multinomial_path).
template <class Scalar>
struct RoundKernel<Scalar>::Fast : CountPacking {
  std::vector<std::uint32_t> packed;  // add_target's

  // multinomial_path: the multisets of acts whose round can continue, by their words in a key
  // [act, count, ...] -> index + 1 into continuing_results (their apply stage's results); per act
  // type the largest count in any of them (a first, cheap test of admissible); the counts of the
  // inactive classes, packed (added to every target's counts).
  FlatKeyMap<std::uint32_t> continuing_index;
  std::vector<const ApplyResult<Scalar>*> continuing_results;
  std::vector<std::uint32_t> act_max;
  std::vector<std::uint32_t> rest_counts, rest_packed, target_packed;
};

template <class Scalar>
RoundKernel<Scalar>::~RoundKernel() = default;

template <class Scalar>
RoundKernel<Scalar>::RoundKernel(const Model& model, bool track_rules, bool iid_path, const RuleParameters* parameters,
                                 const WorldFunctions* world)
    : model_(model),
      owned_world_(world ? nullptr : make_world(model)),
      world_(world ? world : owned_world_.get()),
      track_rules_(track_rules),
      iid_path_(iid_path && !world_->roles_matter()),  // the walk carries no roles
      istates_(model.controller->istates.size()),
      roles_(world_->role_count()),
      types_(model, track_rules, world_->roles_matter()),
      outcomes_(model, *world_, types_, parameters),
      effects_(*world_),
      segments_(track_rules),
      apply_(*world_, effects_, segments_, moves_, types_, track_rules),
      fast_(std::make_unique<Fast>()) {}

template <class Scalar>
bool RoundKernel<Scalar>::inert(int ctx, IStateId m, std::uint32_t relevant_mask) {
  // A class is inert in s if, whatever Cr is, its robots keep m, send no relevant message and do
  // not act: they cannot change anything, so they need not be combined.
  for (std::uint32_t S = 0;; S = (S - relevant_mask) & relevant_mask) {
    const auto& o = outcomes_.outcomes(ctx, m, S);
    if (o.size() != 1 || o[0].next != m || o[0].act != kNoAct || o[0].message != kNoMessage || !(o[0].p == Scalar(1)))
      return false;
    if (S == relevant_mask) break;
  }
  return true;
}

template <class Scalar>
void RoundKernel<Scalar>::add_target(StateId s, int segment, const std::vector<std::uint32_t>& counts, const Scalar& p,
                                     RoundDistribution<Scalar>& out) {
  if (is_zero(p)) return;
  fast_->packed.resize(fast_->words);
  fast_->pack(counts.data(), fast_->packed.data());
  add_packed_target(s, segment, fast_->packed.data(), p, out);
}

// The targets are indexed by (state, segment, sent, packed counts): a key of 3 + Fast::words words.
template <class Scalar>
void RoundKernel<Scalar>::add_packed_target(StateId s, int segment, const std::uint32_t* packed, const Scalar& p,
                                            RoundDistribution<Scalar>& out) {
  if (is_zero(p)) return;
  const std::size_t W = fast_->words;
  const std::size_t M = static_cast<std::size_t>(classes());
  // (sized by round(); copies, not inserts: this runs for every term of a round)
  key_buffer_[0] = static_cast<std::uint32_t>(s);
  key_buffer_[1] = static_cast<std::uint32_t>(segment);
  key_buffer_[2] = round_sent_;
  std::copy(packed, packed + W, key_buffer_.begin() + 3);
  std::size_t& slot = target_index_[key_buffer_];
  if (slot == 0) {
    slot = out.target_p.size() + 1;
    out.target_state.push_back(s);
    out.target_segment.push_back(segment);
    out.target_sent.push_back(round_sent_);
    const std::size_t at = out.target_counts.size();
    out.target_counts.resize(at + M);
    fast_->unpack(packed, out.target_counts.data() + at);
    out.target_p.push_back(p);
    if (max_targets_ > 0 && !counting_targets_ && (out.target_p.size() > max_targets_ || !successors_.empty())) {
      counting_targets_ = true;  // catch up with the targets before this one
      for (std::size_t i = 0; i + 1 < out.target_p.size(); ++i)
        count_successor(out.target_state[i], out.target_counts.data() + i * M, M, out.target_sent[i]);
    }
    if (counting_targets_) count_successor(s, out.target_counts.data() + at, M, round_sent_);
  } else {
    out.target_p[slot - 1] += p;
  }
}

template <class Scalar>
void RoundKernel<Scalar>::count_successor(StateId s, const std::uint32_t* counts, std::size_t classes, std::uint32_t sent) {
  // The chain's own key of that state (ChainBuilder.cpp, intern): different segments of moves are
  // one chain state, and lumping adds up the robots of internal states that act alike.
  successor_key_.assign(2 + classes, 0u);
  successor_key_[0] = static_cast<std::uint32_t>(s);
  successor_key_[1] = sent;  // 0 unless the chain records the messages sent
  if (lumping_) lumping_->canonicalize(s, counts, successor_key_.data() + 2, classes);
  else std::copy(counts, counts + classes, successor_key_.begin() + 2);
  char& seen = successors_[successor_key_];
  if (seen) return;
  seen = 1;
  if (successors_.size() > max_targets_) too_many_(round_state_, successors_.size());
}

// The guard inside the walk of one class (issue 12, defect 8). The walk's keys only become targets
// after its last robot, and with a million robots whose internal states are counted the walk does
// ~1e12 key updates before then, so the end-of-round count comes far too late. Each key of the
// layer after j robots with all of S sent (Q = full) is, though, the start of a genuine successor:
// let the remaining `left` robots all take outcome types that do not act (they keep s_cur, Q and
// the segment), in a fixed composition d over those types. The round then ends in
// (s_cur, counts of the key + counts of d) with probability at least mass * P(d), every term of
// the chain being non-negative; and distinct keys give distinct successors, because adding the same
// d (and canonicalizing, a linear map) keeps them apart. So the distinct successors of these keys
// are a lower bound on the round's, and past --max-states the round can stop now. Only keys whose
// bound mass * P(d) is clearly representable (> 1e-300, far above where double underflows, so the
// rounding of the walk cannot make the true end state's probability 0 and drop it) are counted: a
// key that is not counted only weakens the bound. P(d) = left! / prod d_t! * prod p_t^d_t is taken
// in logarithms at d near the mode of the non-acting types, where it is largest (about
// 1/sqrt(left) when no robot acts, as in Task 1's S3); if every type acts there is no bound and
// the round is bounded by --time-limit alone.
template <class Scalar>
void RoundKernel<Scalar>::count_walk_successors(const FlatKeyMap<Scalar>& layer, const std::vector<RobotOutcome<Scalar>>& types,
                                                IStateId m, std::uint32_t left, const std::uint32_t* n,
                                                const std::vector<IStateId>& next_values, const std::vector<std::size_t>& next_slot,
                                                bool track_counts, std::uint32_t full) {
  std::vector<std::size_t> quiet;  // types that do not act, with a positive probability
  double total = 0.0;
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i].act == kNoAct && to_double(types[i].p) > 0.0) {
      quiet.push_back(i);
      total += to_double(types[i].p);
    }
  if (quiet.empty()) return;
  // d: floor(left * p_t / total) each, the rest to the most probable type.
  std::vector<std::uint32_t> d(quiet.size(), 0u);
  std::uint64_t given = 0;
  std::size_t most = 0;
  for (std::size_t k = 0; k < quiet.size(); ++k) {
    d[k] = static_cast<std::uint32_t>(static_cast<double>(left) * to_double(types[quiet[k]].p) / total);
    d[k] = std::min(d[k], left);
    given += d[k];
    if (to_double(types[quiet[k]].p) > to_double(types[quiet[most]].p)) most = k;
  }
  if (given > left) return;  // cannot happen (floors), but never count a composition that is not one
  d[most] += left - static_cast<std::uint32_t>(given);
  double log_pd = std::lgamma(static_cast<double>(left) + 1.0);
  std::vector<std::uint32_t> added(next_values.size(), 0u);  // d as counts of the new internal states
  for (std::size_t k = 0; k < quiet.size(); ++k) {
    log_pd += static_cast<double>(d[k]) * std::log(to_double(types[quiet[k]].p)) - std::lgamma(static_cast<double>(d[k]) + 1.0);
    if (!added.empty()) added[next_slot[quiet[k]]] += d[k];
  }
  const double floor_log = std::log(1e-300);
  const std::uint32_t robots = n[m];
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(classes()));
  for (const auto& entry : layer.entries()) {
    poll_work();
    const auto key = layer.key(entry);
    if (key[1] != full) continue;
    const double mass = to_double(entry.value);
    if (!(mass > 0.0) || std::log(mass) + log_pd < floor_log) continue;
    for (int k = 0; k < classes(); ++k) counts[static_cast<std::size_t>(k)] = (k == m && robots > 0) ? 0 : n[k];
    if (track_counts) {
      for (std::size_t v = 0; v < next_values.size(); ++v)
        counts[static_cast<std::size_t>(next_values[v])] += key[3 + v] + added[v];
    } else if (!next_values.empty()) {
      counts[static_cast<std::size_t>(next_values[0])] += robots;
    }
    count_successor(static_cast<StateId>(key[0]), counts.data(), counts.size(), round_sent_);
  }
}

template <class Scalar>
void RoundKernel<Scalar>::add_failure(StateId at, int act, int segment, const Scalar& p, RoundDistribution<Scalar>& out) {
  out.failure += p;
  if (!track_rules_) return;
  for (auto& f : out.failures)
    if (f.at == at && f.act == act && f.segment == segment && f.sent == round_sent_) {
      f.p += p;
      return;
    }
  out.failures.push_back(FailureSource<Scalar>{at, act, segment, p, round_sent_});
}

template <class Scalar>
void RoundKernel<Scalar>::add_success(StateId terminal, int segment, const Scalar& p, RoundDistribution<Scalar>& out) {
  for (auto& e : out.success)
    if (e.state == terminal && e.segment == segment && e.sent == round_sent_) {
      e.p += p;
      return;
    }
  out.success.push_back(RoundEnd<Scalar>{terminal, segment, p, 0, round_sent_});
}

template <class Scalar>
void RoundKernel<Scalar>::round(StateId s, const std::uint32_t* n, RoundDistribution<Scalar>& out) {
  out.classes = classes();
  out.target_state.clear();
  out.target_segment.clear();
  out.target_sent.clear();
  out.target_counts.clear();
  out.target_p.clear();
  out.success.clear();
  out.entries.clear();
  out.failures.clear();
  out.failure = Scalar(0);
  target_index_.clear();
  successors_.clear();
  counting_targets_ = false;
  round_state_ = s;
  std::uint32_t robots = 0;
  for (int c = 0; c < classes(); ++c) robots += n[c];
  fast_->set(static_cast<std::size_t>(classes()), robots);
  key_buffer_.resize(3 + fast_->words);

  const auto& rules = outcomes_.rules(s);
  std::uint32_t relevant_mask = rules.relevant.empty() ? 0u : ((1u << rules.relevant.size()) - 1u);
  // The role counts: what a robot observes and what an action does may depend on them.
  role_counts_.assign(static_cast<std::size_t>(roles_), 0u);
  for (int c = 0; c < classes(); ++c) role_counts_[static_cast<std::size_t>(c / istates_)] += n[c];
  std::vector<int>& active = active_;  // active classes and their observation contexts
  std::vector<int>& contexts = contexts_;
  active.clear();
  contexts.clear();
  for (int c = 0; c < classes(); ++c) {
    if (n[c] == 0) continue;
    const int ctx = outcomes_.context(s, role_counts_.data(), c / istates_);
    if (inert(ctx, c % istates_, relevant_mask)) continue;
    active.push_back(c);
    contexts.push_back(ctx);
  }

  // Every subset S of the relevant messages, as the round's exact Cr (restricted to them).
  const bool iid = active.empty() || (active.size() == 1 && iid_path_);
  for (std::uint32_t S = 0;; S = (S - relevant_mask) & relevant_mask) {
    round_sent_ = 0;  // Cr = S exactly: the tracked messages of S are those the round sent
    for (std::size_t i = 0; i < rules.tracked_bit.size(); ++i)
      if ((S >> i & 1u) && rules.tracked_bit[i] >= 0) round_sent_ |= 1u << rules.tracked_bit[i];
    if (iid) {
      IStateId m = active.empty() ? 0 : active[0];
      iid_path(s, m, active.empty() ? 0u : n[m], n, S, out);
    } else {
      multinomial_path(s, active, contexts, n, S, out);
    }
    if (S == relevant_mask) break;
  }
  if (iid) ++stats_.iid_rounds;
  else ++stats_.multinomial_rounds;
}

// One active class: its robots are i.i.d., and a uniformly random order of all robots makes the
// sequence of their outcomes i.i.d. too, so the round is a walk over robot positions 1..robots
// carrying (s_cur, messages sent so far, counts of new internal states). O(robots) for N = 1000.
template <class Scalar>
void RoundKernel<Scalar>::iid_path(StateId s, IStateId m, std::uint32_t robots, const std::uint32_t* n, std::uint32_t S,
                                   RoundDistribution<Scalar>& out) {
  // Only in a task-graph world: one role, classes are internal states and the context is s.
  static const std::vector<RobotOutcome<Scalar>> kNone;
  const auto& types = robots > 0 ? outcomes_.outcomes(s, m, S) : kNone;
  const int q = __builtin_popcount(S);
  const std::uint32_t full = (1u << q) - 1u;
  const std::size_t width = std::size_t{1} << q;

  // Completion weights: R[k][Q] = total weight of k further robots whose messages, joined to Q,
  // make exactly S. Needed wherever the walk ends early (success, failure) or counts an entry.
  std::vector<Scalar>& mu = walk_.mu;  // [0] = no relevant message
  mu.assign(static_cast<std::size_t>(q) + 1, Scalar(0));
  std::vector<std::uint32_t>& type_bit = walk_.type_bit;
  type_bit.resize(types.size());
  for (std::size_t i = 0; i < types.size(); ++i) {
    type_bit[i] = compressed_bit(S, types[i].message);
    int slot = types[i].message < 0 ? 0 : 1 + __builtin_ctz(type_bit[i]);
    mu[static_cast<std::size_t>(slot)] += types[i].p;
  }
  std::vector<Scalar>& R = walk_.R;
  R.assign((static_cast<std::size_t>(robots) + 1) * width, Scalar(0));
  R[full] = Scalar(1);
  for (std::uint32_t k = 1; k <= robots; ++k) {
    Scalar* row = &R[k * width];
    const Scalar* prev = &R[(k - 1) * width];
    for (std::uint32_t Q = 0; Q < width; ++Q) {
      Scalar v = mu[0] * prev[Q];
      for (int b = 0; b < q; ++b) v += mu[static_cast<std::size_t>(b) + 1] * prev[Q | (1u << b)];
      row[Q] = v;
    }
  }

  // The distinct new internal states, to count them only when there is more than one.
  std::vector<IStateId>& next_values = walk_.next_values;
  next_values.clear();
  for (const auto& t : types)
    if (std::find(next_values.begin(), next_values.end(), t.next) == next_values.end()) next_values.push_back(t.next);
  const bool track_counts = next_values.size() > 1;
  std::vector<std::size_t>& next_slot = walk_.next_slot;
  next_slot.assign(types.size(), 0);
  for (std::size_t i = 0; i < types.size(); ++i)
    next_slot[i] = static_cast<std::size_t>(std::find(next_values.begin(), next_values.end(), types[i].next) - next_values.begin());

  // Walk state key: [s_cur, Q, segment of moves so far, counts of next_values (when tracked)].
  KeyMap& layer = walk_.layer;
  KeyMap& next_layer = walk_.next_layer;
  layer.clear();
  std::vector<std::uint32_t>& key2 = walk_.key;
  key2.assign({static_cast<std::uint32_t>(s), 0u, 0u});
  if (track_counts) key2.resize(3 + next_values.size(), 0u);
  layer[key2] = Scalar(1);
  using EK = typename Effect<Scalar>::Kind;
  std::size_t next_check = max_targets_ + 1;  // layer sizes at which to count its successors: doubling
  for (std::uint32_t j = 0; j < robots; ++j) {
    const Scalar* completion = &R[(robots - j - 1) * width];
    next_layer.clear();
    for (const auto& entry : layer.entries()) {
      poll_work();
      const auto key = layer.key(entry);
      const Scalar& mass = entry.value;
      StateId s_cur = static_cast<StateId>(key[0]);
      std::uint32_t Q = key[1];
      for (std::size_t i = 0; i < types.size(); ++i) {
        const auto& t = types[i];
        std::uint32_t Q2 = Q | type_bit[i];
        Scalar w = mass * t.p;
        key2.assign(key.begin(), key.end());
        key2[1] = Q2;
        if (track_counts) ++key2[3 + next_slot[i]];
        const int seg = static_cast<int>(key[2]);
        if (t.act == kNoAct) {
          next_layer[key2] += w;
          continue;
        }
        for (const auto& e : effects_.of(s_cur, nullptr, 0, types_.action(t.act))) {
          Scalar p = w * e.p;
          switch (e.kind) {
            case EK::Stay:
              next_layer[key2] += p;
              break;
            case EK::Move: {
              accumulate(out.entries, e.target, Scalar(p * completion[Q2]));
              key2[0] = static_cast<std::uint32_t>(e.target);
              key2[2] = static_cast<std::uint32_t>(segments_.append(seg, PathStep{t.act, e.target}));
              next_layer[key2] += p;
              key2[0] = static_cast<std::uint32_t>(s_cur);
              key2[2] = static_cast<std::uint32_t>(seg);
              break;
            }
            case EK::Success: {
              Scalar c = p * completion[Q2];
              accumulate(out.entries, e.target, c);
              add_success(e.target, segments_.append(seg, PathStep{t.act, e.target}), c, out);
              break;
            }
            case EK::Failure:
              add_failure(s_cur, t.act, seg, Scalar(p * completion[Q2]), out);
              break;
          }
        }
      }
    }
    layer.swap(next_layer);
    if (max_targets_ > 0 && layer.size() >= next_check) {
      count_walk_successors(layer, types, m, robots - j - 1, n, next_values, next_slot, track_counts, full);
      next_check = 2 * layer.size();
    }
  }

  // Every class is counted (the walk has no robots at all when every class is inert, also where
  // roles matter); the walking class m is replaced by its robots' new internal states.
  std::vector<std::uint32_t>& counts = walk_.counts;
  counts.resize(static_cast<std::size_t>(classes()));
  for (const auto& entry : layer.entries()) {
    const auto key = layer.key(entry);
    const Scalar& mass = entry.value;
    if (key[1] != full) continue;  // the messages sent were not exactly S
    for (int k = 0; k < classes(); ++k) counts[static_cast<std::size_t>(k)] = (k == m && robots > 0) ? 0 : n[k];
    if (robots > 0) {
      if (track_counts) {
        for (std::size_t v = 0; v < next_values.size(); ++v) counts[static_cast<std::size_t>(next_values[v])] += key[3 + v];
      } else if (!next_values.empty()) {
        counts[static_cast<std::size_t>(next_values[0])] += robots;
      }
    }
    add_target(static_cast<StateId>(key[0]), static_cast<int>(key[2]), counts, mass, out);
  }
}

// Several active classes: each class's robots fall into outcome types by a multinomial law; the
// classes are combined by convolution keyed by (messages sent, new counts, multiset of acts), and the
// apply stage is evaluated once per multiset of acts.
//
// In two passes, because most rounds with acting robots end the trial (a success or failure before
// the round is over) and then the robots' new counts do not matter: the first pass convolves without
// counts, keyed by (messages sent, acts) only, and settles every multiset of acts whose apply stage
// cannot let the round continue; the second builds the full keys only for the multisets that can,
// and for partial multisets of acts contained in one of them (issue 10: the 1000-robot internal-state
// example built ~1.7e8 keys of rounds that could not continue).
template <class Scalar>
void RoundKernel<Scalar>::multinomial_path(StateId s, const std::vector<int>& active, const std::vector<int>& contexts,
                                           const std::uint32_t* n, std::uint32_t S, RoundDistribution<Scalar>& out) {
  const int q = __builtin_popcount(S);
  const std::uint32_t full = (1u << q) - 1u;
  const std::size_t M = static_cast<std::size_t>(classes());
  using Acts = std::vector<std::pair<int, std::uint32_t>>;  // (act type, count), ascending

  Fast& f = *fast_;
  const std::size_t W = f.words;  // the words of a packed count vector
  // The multisets of acts whose round can continue (second pass).
  std::vector<Acts>& continuing = mix_.continuing;
  continuing.clear();
  f.continuing_index.clear();
  f.continuing_results.clear();
  f.act_max.clear();
  // P ⊆ K for some continuing K, P given as the (act, count) pairs of a key from position `from`.
  auto admissible = [&](std::span<const std::uint32_t> key, std::size_t from) {
    for (std::size_t i = from; i < key.size(); i += 2)  // every count is positive: act_max 0 rejects
      if (key[i] >= f.act_max.size() || key[i + 1] > f.act_max[key[i]]) return false;
    if (continuing.size() == 1) return true;  // then act_max is that K
    for (const Acts& K : continuing) {
      bool inside = true;
      for (std::size_t i = from; inside && i < key.size(); i += 2) {
        auto it = std::lower_bound(K.begin(), K.end(), std::pair<int, std::uint32_t>{static_cast<int>(key[i]), 0u});
        inside = it != K.end() && it->first == static_cast<int>(key[i]) && it->second >= key[i + 1];
      }
      if (inside) return true;
    }
    return false;
  };

  // One pass: the convolution of the active classes. Key layout: [Q, (n'_0 .. n'_{M-1} packed in
  // W words (Fast) when with_counts), act_1, count_1, act_2, count_2, ...] with acts ascending; n'
  // counts every robot by (its role at the start of the round, its new internal state).
  auto convolve = [&](bool with_counts, bool filtered, KeyMap& conv) -> bool {
    const std::size_t H = with_counts ? 1 + W : 1;  // where the acts start
    std::vector<std::uint32_t>& k = mix_.merged;
    // Written through a pointer into a buffer big enough for any merge: push_back's checks were a
    // good part of the convolution.
    auto merge = [&](std::span<const std::uint32_t> a, std::span<const std::uint32_t> b) -> std::span<const std::uint32_t> {
      if (k.size() < a.size() + b.size()) k.resize(a.size() + b.size());
      std::uint32_t* o = k.data();
      *o++ = a[0] | b[0];
      for (std::size_t i = 1; i < H; ++i) *o++ = a[i] + b[i];
      std::size_t i = H, j = H;
      while (i < a.size() || j < b.size()) {
        if (j >= b.size() || (i < a.size() && a[i] < b[j])) {
          *o++ = a[i];
          *o++ = a[i + 1];
          i += 2;
        } else if (i >= a.size() || b[j] < a[i]) {
          *o++ = b[j];
          *o++ = b[j + 1];
          j += 2;
        } else {
          *o++ = a[i];
          *o++ = a[i + 1] + b[j + 1];
          i += 2;
          j += 2;
        }
      }
      return {k.data(), static_cast<std::size_t>(o - k.data())};
    };
    std::vector<std::uint32_t>& key = mix_.key;
    Acts& acts = mix_.acts;
    conv.clear();
    key.assign(H, 0u);
    conv[key] = Scalar(1);
    for (std::size_t a = 0; a < active.size(); ++a) {
      const int klass = active[a];
      const std::size_t role_base = static_cast<std::size_t>(klass / istates_) * static_cast<std::size_t>(istates_);
      const auto& types = outcomes_.outcomes(contexts[a], klass % istates_, S);
      const std::uint32_t robots = n[klass];
      if (types.empty()) return false;  // no outcome of this class is consistent with Cr = S
      const std::size_t T = types.size();
      // Powers p_t^k for k = 0..robots.
      std::vector<std::vector<Scalar>>& power = mix_.power;
      if (power.size() < T) power.resize(T);
      for (std::size_t t = 0; t < T; ++t) {
        power[t].assign(robots + 1, Scalar(1));
        for (std::uint32_t e = 1; e <= robots; ++e) power[t][e] = power[t][e - 1] * types[t].p;
      }
      KeyMap& cls = mix_.cls;
      cls.clear();
      std::vector<std::uint32_t>& c = mix_.c;
      c.assign(T, 0);
      key.resize(H + 2 * T);  // a key of this class: at most T acts (written in place, no push_back)
      std::uint64_t enumerated = 0;
      // Compositions c_0 + ... + c_{T-1} = robots, with weight robots! / prod c_t! * prod p_t^c_t.
      // (A generic lambda calling itself: std::function's indirect calls cost much of the build.)
      auto rec = [&](auto& self, std::size_t t, std::uint32_t left, Scalar weight) -> void {
        if (t + 1 == T) {
          c[t] = left;
          weight *= power[t][left];
          if (is_zero(weight)) return;
          poll_work();
          if (++enumerated > kMaxCompositions)
            throw LimitError("one round from task state '" + model_.state_name(s) + "' combines more than " +
                             std::to_string(kMaxCompositions) + " outcome compositions of one internal state; the exact engine cannot handle this many robots with this controller (use mrsc simulate, or fewer --robots)");
          std::fill(key.begin(), key.begin() + static_cast<std::ptrdiff_t>(H), 0u);
          acts.clear();
          for (std::size_t i = 0; i < T; ++i) {
            if (c[i] == 0) continue;
            key[0] |= compressed_bit(S, types[i].message);
            if (with_counts) {
              const std::size_t cl = role_base + static_cast<std::size_t>(types[i].next);
              key[1 + f.word_of[cl]] += c[i] << f.shift_of[cl];
            }
            if (types[i].act != kNoAct) {
              auto it = std::find_if(acts.begin(), acts.end(), [&](const auto& x) { return x.first == types[i].act; });
              if (it == acts.end()) acts.emplace_back(types[i].act, c[i]);
              else it->second += c[i];
            }
          }
          std::sort(acts.begin(), acts.end());
          std::size_t length = H;
          for (const auto& [act, count] : acts) {
            key[length++] = static_cast<std::uint32_t>(act);
            key[length++] = count;
          }
          const std::span<const std::uint32_t> leaf(key.data(), length);
          if (filtered && !admissible(leaf, H)) return;
          cls[leaf] += weight;
          return;
        }
        // C(left, e) by its recurrence: the O(e) formula per term made this loop quadratic.
        Scalar choose(1);
        for (std::uint32_t e = 0; e <= left; ++e) {
          if (e > 0) choose = choose * Scalar(left - e + 1) / Scalar(e);
          c[t] = e;
          Scalar w = weight * choose * power[t][e];
          if (!is_zero(w)) self(self, t + 1, left - e, w);
        }
      };
      rec(rec, 0, robots, Scalar(1));
      stats_.compositions += enumerated;
      KeyMap& next = mix_.next;
      next.clear();
      for (const auto& ea : conv.entries())
        for (const auto& eb : cls.entries()) {
          poll_work();
          const auto merged = merge(conv.key(ea), cls.key(eb));
          if (filtered && !admissible(merged, H)) continue;
          next[merged] += ea.value * eb.value;
        }
      conv.swap(next);
    }
    return true;
  };

  // The mid-round ends of a round whose acts are K, weighted P: success, failure, entries.
  auto add_ends = [&](const ApplyResult<Scalar>& r, const Scalar& P) {
    for (const auto& x : r.success) add_success(x.state, x.segment, Scalar(P * x.p), out);
    for (const auto& [st, p] : r.entries) accumulate(out.entries, st, Scalar(P * p));
    if (track_rules_) {
      for (const auto& f : r.failures) add_failure(f.at, f.act, f.segment, Scalar(P * f.p), out);
    } else {
      out.failure += P * r.failure;
    }
  };

  // Pass 1: (messages, acts) only.
  KeyMap& conv = mix_.conv;
  if (!convolve(false, false, conv)) return;
  Acts& K = mix_.K;
  for (const auto& entry : conv.entries()) {
    const auto key = conv.key(entry);
    if (key[0] != full) continue;  // the messages sent were not exactly S
    K.clear();
    for (std::size_t i = 1; i < key.size(); i += 2) K.emplace_back(static_cast<int>(key[i]), key[i + 1]);
    // A reference: the memo's elements stay in place when it grows (std::unordered_map).
    const ApplyResult<Scalar>& r = apply_.apply(s, role_counts_.data(), K);
    if (r.end.empty()) {
      add_ends(r, entry.value);  // the round cannot continue: the counts do not matter
      continue;
    }
    continuing.push_back(K);
    f.continuing_results.push_back(&r);
    f.continuing_index[key.subspan(1)] = static_cast<std::uint32_t>(f.continuing_results.size());
    for (const auto& [act, count] : K) {
      if (static_cast<std::size_t>(act) >= f.act_max.size()) f.act_max.resize(static_cast<std::size_t>(act) + 1, 0u);
      f.act_max[static_cast<std::size_t>(act)] = std::max(f.act_max[static_cast<std::size_t>(act)], count);
    }
  }
  if (continuing.empty()) return;

  // Pass 2: the full keys of the rounds that can continue. The classes left out (inactive) keep
  // their robots: their counts are added to every target's, packed.
  f.rest_counts.assign(M, 0u);
  for (int c = 0; c < classes(); ++c)
    if (n[c] > 0 && std::find(active.begin(), active.end(), c) == active.end()) f.rest_counts[static_cast<std::size_t>(c)] = n[c];
  f.rest_packed.resize(W);
  f.pack(f.rest_counts.data(), f.rest_packed.data());
  f.target_packed.resize(W);
  convolve(true, true, conv);
  std::vector<std::uint32_t>& counts = mix_.counts;
  std::vector<std::uint32_t>& moved = mix_.moved;
  counts.resize(M);
  for (const auto& entry : conv.entries()) {
    const auto key = conv.key(entry);
    const Scalar& P = entry.value;
    if (key[0] != full) continue;
    const std::uint32_t* index = f.continuing_index.find(key.subspan(1 + W));
    if (!index) continue;  // settled in pass 1
    const ApplyResult<Scalar>& r = *f.continuing_results[*index - 1];
    for (std::size_t w = 0; w < W; ++w) f.target_packed[w] = key[1 + w] + f.rest_packed[w];
    bool unpacked = false;
    for (const auto& x : r.end) {
      if (x.moves == 0) {
        add_packed_target(x.state, x.segment, f.target_packed.data(), Scalar(P * x.p), out);
        continue;
      }
      // Robots whose action changed their role end the round in their new role's class.
      if (!unpacked) f.unpack(f.target_packed.data(), counts.data());
      unpacked = true;
      moved = counts;
      for (const RoleMove& mv : moves_.of(x.moves)) {
        const auto next = static_cast<std::size_t>(types_.next(mv.act));
        moved[static_cast<std::size_t>(types_.role(mv.act)) * static_cast<std::size_t>(istates_) + next] -= mv.count;
        moved[static_cast<std::size_t>(mv.role) * static_cast<std::size_t>(istates_) + next] += mv.count;
      }
      add_target(x.state, x.segment, moved, Scalar(P * x.p), out);
    }
    add_ends(r, P);
  }
}

template class RoundKernel<double>;
template class RoundKernel<mpq_class>;
template class RoundKernel<Dual>;
template class RoundKernel<Interval>;
template class RoundKernel<RatFun>;

}  // namespace mrsc
