// The exact one-round transition distribution of the counting-abstraction chain: from (s, n) to
// (s', n'), success or failure, combining the robots as multinomials (docs/exact-analysis.md).
// n counts robots per class (role, internal state); a task-graph world has one role.
#pragma once

#include "mrsc/model/StopCondition.hpp"
#include "mrsc/model/Model.hpp"
#include "mrsc/util/FlatKeyMap.hpp"
#include "mrsc/verifier/chain/ActTypes.hpp"
#include "mrsc/verifier/chain/ApplyStage.hpp"
#include "mrsc/verifier/chain/IStateLumping.hpp"
#include "mrsc/verifier/chain/RobotOutcomes.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

namespace mrsc {

// Everything one round from one chain state can do. Targets are end-of-round states that are still
// running; `success` is split by terminal state; `entries` counts task states entered (for reach).
template <class Scalar>
struct RoundDistribution {
  int classes = 0;                     // length of each count vector: roles x internal states
  std::vector<StateId> target_state;   // one per target
  std::vector<int> target_segment;     // the round's moves to get there (0 unless rules are tracked)
  std::vector<std::uint32_t> target_sent;  // the tracked messages sent in the round (0 unless tracked)
  std::vector<std::uint32_t> target_counts;  // flat, istates per target
  std::vector<Scalar> target_p;
  std::vector<RoundEnd<Scalar>> success;  // terminal state reached, with the round's moves
  Scalar failure{};
  std::vector<std::pair<StateId, Scalar>> entries;
  std::vector<FailureSource<Scalar>> failures;  // only when rules are tracked

  std::size_t size() const { return target_p.size(); }
};

struct KernelStats {
  std::uint64_t iid_rounds = 0;          // chain states done by the one-active-class path
  std::uint64_t multinomial_rounds = 0;  // chain states done by the multinomial path
  std::uint64_t compositions = 0;        // class compositions enumerated
};

template <class Scalar>
class RoundKernel {
public:
  // track_rules: act types are Act rule indices, and failures are attributed (for --explain).
  // iid_path: use the O(N) walk when one class is active (off only to test it against the other).
  // parameters: rule probabilities whose derivatives a Dual chain carries (Dual.hpp).
  // world: the world functions to use instead of the model's own (make_world); must outlive the kernel.
  RoundKernel(const Model& model, bool track_rules, bool iid_path = true, const RuleParameters* parameters = nullptr,
              const WorldFunctions* world = nullptr);
  ~RoundKernel();

  // The guards inside one round (issue 12, defect 8): a round with more distinct successors than
  // max_successors throws (the chain could not hold them: --max-states), and `stop` is polled while
  // compositions are enumerated and convolved (--time-limit, Ctrl-C), so that one huge round (a
  // million robots) stops like the states between rounds do. Successors are counted as the chain
  // keys them: (task state, tracked messages sent, count vector canonicalized by `lumping`, which
  // may be null); so distinct ones are distinct chain states. The walk of one class counts them
  // before its end (count_walk_successors). too_many(s, found) reports it (it must throw).
  void set_guard(const StopCondition* stop, std::uint64_t max_successors, const IStateLumping* lumping,
                 std::function<void(StateId, std::uint64_t)> too_many) {
    stop_ = stop;
    max_targets_ = max_successors;
    lumping_ = lumping;
    too_many_ = std::move(too_many);
  }

  // Record which of `tracked` each round sent (bit i of target_sent, RoundEnd::sent and
  // FailureSource::sent is tracked[i]), for the sent(c) labels of mrsc query. Before the first round.
  void track_messages(std::vector<MessageId> tracked) { outcomes_.track_messages(std::move(tracked)); }

  // One round from task state s with count vector n (n[c] robots in class c = role * istates + m).
  void round(StateId s, const std::uint32_t* n, RoundDistribution<Scalar>& out);

  // The internal-state classes of IStateLumping.hpp, from this kernel's own outcome distributions
  // (none where roles matter: the lumping is defined for task-graph worlds).
  IStateLumping lumping() { return world_->roles_matter() ? IStateLumping{} : lump_istates(model_, outcomes_, effects_); }

  const KernelStats& stats() const { return stats_; }
  int istates() const { return istates_; }
  int roles() const { return roles_; }
  int classes() const { return roles_ * istates_; }
  const WorldFunctions& world() const { return *world_; }
  const SegmentTable& segments() const { return segments_; }
  ActionId action_of(int act) const { return types_.action(act); }

private:
  using KeyMap = FlatKeyMap<Scalar>;

  bool inert(int ctx, IStateId m, std::uint32_t relevant_mask);
  void iid_path(StateId s, IStateId m, std::uint32_t robots, const std::uint32_t* n, std::uint32_t S, RoundDistribution<Scalar>& out);
  void multinomial_path(StateId s, const std::vector<int>& active, const std::vector<int>& contexts, const std::uint32_t* n,
                        std::uint32_t S, RoundDistribution<Scalar>& out);
  void add_target(StateId s, int segment, const std::vector<std::uint32_t>& counts, const Scalar& p, RoundDistribution<Scalar>& out);
  // The same with the counts packed as the round's Packing (RoundKernel.cpp) lays them out.
  void add_packed_target(StateId s, int segment, const std::uint32_t* packed, const Scalar& p, RoundDistribution<Scalar>& out);
  void add_failure(StateId at, int act, int segment, const Scalar& p, RoundDistribution<Scalar>& out);
  void add_success(StateId terminal, int segment, const Scalar& p, RoundDistribution<Scalar>& out);
  void count_successor(StateId s, const std::uint32_t* counts, std::size_t classes, std::uint32_t sent);
  void count_walk_successors(const FlatKeyMap<Scalar>& layer, const std::vector<RobotOutcome<Scalar>>& types, IStateId m,
                             std::uint32_t left, const std::uint32_t* n, const std::vector<IStateId>& next_values,
                             const std::vector<std::size_t>& next_slot, bool track_counts, std::uint32_t full);

  const Model& model_;
  std::unique_ptr<WorldFunctions> owned_world_;
  const WorldFunctions* world_;
  bool track_rules_;
  bool iid_path_;
  int istates_;
  int roles_;
  ActTypes types_;
  RobotOutcomes<Scalar> outcomes_;
  EffectTable<Scalar> effects_;
  SegmentTable segments_;
  MoveTable moves_;
  ApplyStage<Scalar> apply_;
  std::vector<std::uint32_t> role_counts_;  // per round: robots per role
  FlatKeyMap<std::size_t> target_index_;  // per round: (state, segment, counts) -> target + 1
  std::vector<std::uint32_t> key_buffer_;
  // The faster paths' per-round state (count vectors packed into few words, the lookups of the
  // second pass), defined in RoundKernel.cpp so that changing it does not rebuild its includers.
  struct Fast;
  std::unique_ptr<Fast> fast_;
  KernelStats stats_;
  const StopCondition* stop_ = nullptr;
  std::uint64_t max_targets_ = 0;  // 0: no bound
  const IStateLumping* lumping_ = nullptr;
  FlatKeyMap<char> successors_;   // per round: the distinct successor chain keys found so far
  // Per round: every target so far is in successors_. Until a round has more targets than the guard
  // (or its walk has counted successors), they are not counted: there are at most as many distinct
  // successors as targets, so the guard cannot be passed, and the usual round pays nothing for it.
  bool counting_targets_ = false;
  std::vector<std::uint32_t> successor_key_;
  std::uint64_t work_ = 0;         // enumeration steps, for polling stop_ every few thousand
  StateId round_state_ = 0;
  std::uint32_t round_sent_ = 0;  // the tracked messages of the message set S being summed over
  void poll_work() {
    if (stop_ && (++work_ & 0x3fff) == 0) stop_->check("building the chain (inside one round)");
  }
  std::function<void(StateId, std::uint64_t)> too_many_;

  // The buffers of one round, kept between rounds (cleared, their capacity kept) so that a round
  // allocates next to nothing: malloc and free were a tenth of the chain build (issue 10).
  std::vector<int> active_, contexts_;
  struct WalkScratch {  // iid_path
    std::vector<Scalar> mu, R;
    std::vector<std::uint32_t> type_bit, key, counts;
    std::vector<IStateId> next_values;
    std::vector<std::size_t> next_slot;
    KeyMap layer, next_layer;
  } walk_;
  struct MixScratch {  // multinomial_path
    std::vector<std::vector<std::pair<int, std::uint32_t>>> continuing;
    std::vector<std::pair<int, std::uint32_t>> acts, K;
    std::vector<std::uint32_t> merged, key, c, counts, moved;
    std::vector<std::vector<Scalar>> power;
    KeyMap conv, cls, next;
  } mix_;
};

}  // namespace mrsc
