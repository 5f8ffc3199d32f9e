// Step 5 of docs/semantics.md: the acting robots' actions applied one at a time in a uniformly
// random order, each outcome drawn from the world's P in the CURRENT configuration, with mid-round ends.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/util/FlatKeyMap.hpp"
#include "mrsc/util/HugePages.hpp"
#include "mrsc/verifier/chain/ActTypes.hpp"
#include "mrsc/verifier/chain/Scalar.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <compare>
#include <cstdint>
#include <deque>
#include <memory_resource>
#include <span>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace mrsc {

// What one action does in one configuration, with the task's verdict already applied.
template <class Scalar>
struct Effect {
  enum class Kind { Stay, Move, Success, Failure };
  Kind kind = Kind::Stay;
  StateId target = -1;  // Move and Success: the task state entered
  RoleId role = 0;      // the acting robot's role afterwards
  Scalar p{};
};

// The world's P (WorldFunctions::apply) in the kernel's number type, equal outcomes merged,
// cached per (s, a) in a task-graph world and per (s, roles, own role, a) where roles matter.
// References stay valid while the table lives.
template <class Scalar>
class EffectTable {
public:
  explicit EffectTable(const WorldFunctions& world) : world_(world) {}
  const std::vector<Effect<Scalar>>& of(StateId s, const std::uint32_t* roles, RoleId own, ActionId a);

private:
  const std::vector<Effect<Scalar>>& make(StateId s, const std::uint32_t* roles, RoleId own, ActionId a);
  const WorldFunctions& world_;
  std::deque<std::vector<Effect<Scalar>>> store_;
  std::unordered_map<std::uint64_t, std::size_t> by_state_action_;
  FlatKeyMap<std::size_t> by_configuration_;  // [s, own, a, roles...] -> index + 1
  std::vector<std::uint32_t> key_;
};

// One move of the task during a round: the act type that made it and the task state it entered.
struct PathStep {
  int act = -1;
  StateId entered = -1;
  friend auto operator<=>(const PathStep&, const PathStep&) = default;
};

// Interned sequences of moves within one round ("segments"), for failure paths (--explain). Id 0 is
// the empty segment. When disabled every segment is 0, so nothing is split and nothing costs.
class SegmentTable {
public:
  explicit SegmentTable(bool enabled) : enabled_(enabled), segments_(1) {}
  bool enabled() const { return enabled_; }
  int append(int segment, PathStep step);   // segment followed by step
  int prepend(PathStep step, int segment);  // step followed by segment
  int add(const std::vector<PathStep>& steps) { return enabled_ ? intern(steps) : 0; }  // another table's segment
  const std::vector<PathStep>& steps(int id) const { return segments_[static_cast<std::size_t>(id)]; }
  int size() const { return static_cast<int>(segments_.size()); }
  const std::vector<std::vector<PathStep>>& all() const { return segments_; }

private:
  int intern(std::vector<PathStep> steps);
  struct Hash {
    std::size_t operator()(const std::vector<PathStep>& v) const noexcept;
  };
  bool enabled_;
  std::vector<std::vector<PathStep>> segments_;
  std::unordered_map<std::vector<PathStep>, int, Hash> index_;
};

// Where a round's failure happened, for attribution (--explain): the task state s_cur at the moment,
// the act type (action or Act rule) that caused it, and the moves of the round before it.
template <class Scalar>
struct FailureSource {
  StateId at = -1;
  int act = -1;
  int segment = 0;
  Scalar p{};
  std::uint32_t sent = 0;  // the round's tracked messages sent (RobotOutcomes::track_messages); set by the kernel
};

// A way the round can end: in task state `state` (still running, or the terminal reached), after
// the moves of `segment`, with the role changes `moves` (MoveTable; 0 in a task-graph world).
template <class Scalar>
struct RoundEnd {
  StateId state = -1;
  int segment = 0;
  Scalar p{};
  int moves = 0;
  std::uint32_t sent = 0;  // the round's tracked messages sent (RobotOutcomes::track_messages); set by the kernel
};

// The distribution of what the apply stage does to the task, for one start configuration and one
// multiset of act types. Entries count every task state entered (the start excluded), for reach.
// As apply() returns it: views of the memo's copy (ApplyStage), which stays in place.
template <class Scalar>
struct ApplyResult {
  std::span<const RoundEnd<Scalar>> end;                // the round ends here, task still running
  std::span<const RoundEnd<Scalar>> success;            // the terminal state reached
  Scalar failure{};
  std::span<const std::pair<StateId, Scalar>> entries;  // expected entries into each task state
  std::span<const FailureSource<Scalar>> failures;      // split of `failure` (when tracked)
};

// The same while apply() computes it.
template <class Scalar>
struct ApplyDraft {
  std::vector<RoundEnd<Scalar>> end, success;
  Scalar failure{};
  std::vector<std::pair<StateId, Scalar>> entries;
  std::vector<FailureSource<Scalar>> failures;
};


// Apply(s, roles, K) for a multiset K of act types, memoised: a pure function of the model, shared by
// every chain state. Recursion: the next action is act type t with probability K_t / |K|.
template <class Scalar>
class ApplyStage {
public:
  ApplyStage(const WorldFunctions& world, EffectTable<Scalar>& effects, SegmentTable& segments, MoveTable& moves, const ActTypes& types,
             bool track_failures);

  // K as (act type, count) pairs sorted by act type, every count > 0. `roles`: the role counts at
  // the start of the apply stage (read only where roles matter).
  const ApplyResult<Scalar>& apply(StateId s, const std::uint32_t* roles, const std::vector<std::pair<int, std::uint32_t>>& K);

private:
  const WorldFunctions& world_;
  EffectTable<Scalar>& effects_;
  SegmentTable& segments_;
  MoveTable& moves_;
  const ActTypes& types_;
  bool track_failures_;
  // The memo: key [s, roles (where they matter), K as act, count, ...] -> index + 1 into memo_, a
  // deque so that the references apply() returns stay valid as it grows. A finished result's lists
  // are copied at their size into arena_, which only grows (nothing in the memo is ever dropped
  // alone), in huge pages: as vectors of their own, with a heap allocation each, they were about
  // half of the multi-foraging build's page faults. Number types that need destroying (rationals,
  // rational functions) keep their drafts instead, in drafts_, and the views point there.
  FlatKeyMap<std::uint32_t> memo_index_;
  HugePageResource pages_;
  std::pmr::monotonic_buffer_resource arena_{std::size_t{64} << 10, &pages_};  // small chunks first: most memos are small
  std::pmr::deque<ApplyResult<Scalar>> memo_{&arena_};
  std::deque<ApplyDraft<Scalar>> drafts_;
  template <class T>
  std::span<const T> keep(const std::vector<T>& v);
  std::vector<std::uint32_t> lookup_;  // the key of the current lookup
  // What a call that misses the memo works with, one per depth of the recursion and kept between
  // calls (a deque: deeper calls add levels without moving this one's): the indexes of its ends and
  // successes, the multiset left after each pick, the role counts, its own key. Allocated afresh per
  // call they were a seventh of the multi-foraging build (malloc and free, docs/performance.md).
  struct Level {
    FlatKeyMap<std::uint32_t> ends, successes;  // (state, segment, moves) -> index + 1 into the result's list
    std::vector<std::pair<int, std::uint32_t>> rest;
    std::vector<std::uint32_t> next_roles, key;
  };
  std::deque<Level> levels_;
  std::size_t depth_ = 0;
};

}  // namespace mrsc
