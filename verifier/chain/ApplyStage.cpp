// The apply stage (docs/semantics.md step 5) by exact recursion over the remaining multiset of
// actions: a uniformly random order is "draw the next action uniformly from those left".
#include "mrsc/verifier/chain/ApplyStage.hpp"

#include "mrsc/verifier/chain/Dual.hpp"
#include "mrsc/verifier/chain/Interval.hpp"
#include "mrsc/verifier/chain/RatFun.hpp"

#include <algorithm>

namespace mrsc {

template <class Scalar>
const std::vector<Effect<Scalar>>& EffectTable<Scalar>::of(StateId s, const std::uint32_t* roles, RoleId own, ActionId a) {
  if (!world_.roles_matter()) {
    const std::uint64_t key = (static_cast<std::uint64_t>(s) << 32) | static_cast<std::uint32_t>(a);
    auto it = by_state_action_.find(key);
    if (it != by_state_action_.end()) return store_[it->second];
    const auto& made = make(s, roles, own, a);
    by_state_action_.emplace(key, store_.size() - 1);
    return made;
  }
  key_.clear();
  key_.push_back(static_cast<std::uint32_t>(s));
  key_.push_back(static_cast<std::uint32_t>(own));
  key_.push_back(static_cast<std::uint32_t>(a));
  key_.insert(key_.end(), roles, roles + world_.role_count());
  std::size_t& slot = by_configuration_[key_];
  if (slot != 0) return store_[slot - 1];
  const auto& made = make(s, roles, own, a);
  slot = store_.size();
  return made;
}

template <class Scalar>
const std::vector<Effect<Scalar>>& EffectTable<Scalar>::make(StateId s, const std::uint32_t* roles, RoleId own, ActionId a) {
  std::vector<ActionOutcome<Probability>> outcomes;
  world_.apply(s, roles, own, a, outcomes);
  // An action whose idle outcome the kernel folded into the competency action (RobotOutcomes) is
  // applied given that it takes effect: drop that outcome (the last) and divide by 1 - q.
  const auto idle = world_.idle_probability(own, a);
  Scalar scale(1);
  if (idle) {
    outcomes.pop_back();
    scale = Scalar(1) - prob<Scalar>(*idle);
  }
  std::vector<Effect<Scalar>> out;
  for (const auto& o : outcomes) {
    const auto kind = static_cast<typename Effect<Scalar>::Kind>(o.kind);
    const StateId target = (o.kind == ActionOutcome<Probability>::Kind::Move || o.kind == ActionOutcome<Probability>::Kind::Success) ? o.task : -1;
    const Scalar p = idle ? Scalar(prob<Scalar>(o.p) / scale) : prob<Scalar>(o.p);
    if (is_zero(p)) continue;
    auto same = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.kind == kind && e.target == target && e.role == o.role; });
    if (same != out.end()) same->p += p;
    else out.push_back(Effect<Scalar>{kind, target, o.role, p});
  }
  store_.push_back(std::move(out));
  return store_.back();
}

std::size_t SegmentTable::Hash::operator()(const std::vector<PathStep>& v) const noexcept {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& s : v) {
    h ^= static_cast<std::uint32_t>(s.act);
    h *= 1099511628211ull;
    h ^= static_cast<std::uint32_t>(s.entered);
    h *= 1099511628211ull;
  }
  return static_cast<std::size_t>(h ^ (h >> 29));
}

int SegmentTable::intern(std::vector<PathStep> steps) {
  if (steps.empty()) return 0;
  auto it = index_.find(steps);
  if (it != index_.end()) return it->second;
  int id = static_cast<int>(segments_.size());
  segments_.push_back(steps);
  index_.emplace(std::move(steps), id);
  return id;
}

int SegmentTable::append(int segment, PathStep step) {
  if (!enabled_) return 0;
  std::vector<PathStep> v = segments_[static_cast<std::size_t>(segment)];
  v.push_back(step);
  return intern(std::move(v));
}

int SegmentTable::prepend(PathStep step, int segment) {
  if (!enabled_) return 0;
  std::vector<PathStep> v{step};
  const auto& rest = segments_[static_cast<std::size_t>(segment)];
  v.insert(v.end(), rest.begin(), rest.end());
  return intern(std::move(v));
}

template <class Scalar>
ApplyStage<Scalar>::ApplyStage(const WorldFunctions& world, EffectTable<Scalar>& effects, SegmentTable& segments, MoveTable& moves,
                               const ActTypes& types, bool track_failures)
    : world_(world), effects_(effects), segments_(segments), moves_(moves), types_(types), track_failures_(track_failures) {}

namespace {

// The ends of one apply() call, merged by (state, segment, role moves) through an index: where
// roles change, one call can have thousands of distinct ends, and a linear search is quadratic. The
// index is the caller's, reused (ApplyStage::Level); the list keeps the order ends are first met.
template <class Scalar>
class EndList {
public:
  EndList(std::vector<RoundEnd<Scalar>>& into, FlatKeyMap<std::uint32_t>& index) : into_(into), index_(index) { index_.clear(); }
  void add(StateId s, int segment, int moves, const Scalar& p) {
    const std::uint32_t key[3] = {static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(segment), static_cast<std::uint32_t>(moves)};
    std::uint32_t& slot = index_[std::span<const std::uint32_t>(key, 3)];
    if (slot == 0) {
      into_.push_back(RoundEnd<Scalar>{s, segment, p, moves});
      slot = static_cast<std::uint32_t>(into_.size());
    } else {
      into_[slot - 1].p += p;
    }
  }

private:
  std::vector<RoundEnd<Scalar>>& into_;
  FlatKeyMap<std::uint32_t>& index_;
};

template <class Scalar>
void accumulate_failure(std::vector<FailureSource<Scalar>>& into, StateId at, int act, int segment, const Scalar& p) {
  for (auto& f : into)
    if (f.at == at && f.act == act && f.segment == segment) {
      f.p += p;
      return;
    }
  into.push_back(FailureSource<Scalar>{at, act, segment, p});
}

}  // namespace

template <class Scalar>
const ApplyResult<Scalar>& ApplyStage<Scalar>::apply(StateId s, const std::uint32_t* roles, const std::vector<std::pair<int, std::uint32_t>>& K) {
  const bool with_roles = world_.roles_matter();
  const std::size_t R = with_roles ? static_cast<std::size_t>(world_.role_count()) : 0;
  std::vector<std::uint32_t>& key = lookup_;  // most calls find their result: no allocation for them
  key.clear();
  key.push_back(static_cast<std::uint32_t>(s));
  if (with_roles) key.insert(key.end(), roles, roles + R);
  std::uint32_t total = 0;
  for (const auto& [t, c] : K) {
    key.push_back(static_cast<std::uint32_t>(t));
    key.push_back(c);
    total += c;
  }
  if (const std::uint32_t* found = memo_index_.find(key)) return memo_[*found - 1];
  // This depth's level (a deque: the deeper ones the recursion adds do not move it); left again on
  // the way out, also when an error unwinds.
  if (levels_.size() <= depth_) levels_.emplace_back();
  Level& level = levels_[depth_];
  struct Deeper {
    std::size_t& depth;
    explicit Deeper(std::size_t& d) : depth(d) { ++depth; }
    ~Deeper() { --depth; }
  } deeper(depth_);
  std::vector<std::uint32_t>& own_key = level.key;  // the recursion below reuses lookup_
  own_key.assign(key.begin(), key.end());

  ApplyDraft<Scalar> r;
  r.failure = Scalar(0);
  EndList<Scalar> ends(r.end, level.ends), successes(r.success, level.successes);
  if (total == 0) {
    r.end.push_back(RoundEnd<Scalar>{s, 0, Scalar(1), 0});
  } else {
    using EK = typename Effect<Scalar>::Kind;
    std::vector<std::uint32_t>& next_roles = level.next_roles;
    if (roles && with_roles) next_roles.assign(roles, roles + R);
    else next_roles.clear();
    std::vector<std::pair<int, std::uint32_t>>& rest = level.rest;
    for (std::size_t i = 0; i < K.size(); ++i) {
      // The next action applied is one of the K_t robots of act type t: probability K_t / |K|.
      Scalar pick = Scalar(K[i].second) / Scalar(total);
      rest.assign(K.begin(), K.end());
      if (--rest[i].second == 0) rest.erase(rest.begin() + static_cast<long>(i));
      const int act = K[i].first;
      const RoleId own = types_.role(act);
      const int base = types_.base(act);  // what --explain attributes to
      // A reference: the effect table keeps its entries in a deque, which insertion never moves.
      const std::vector<Effect<Scalar>>& effects = effects_.of(s, roles, own, types_.action(act));
      for (const auto& e : effects) {
        Scalar p = pick * e.p;
        switch (e.kind) {
          case EK::Failure:
            r.failure += p;
            if (track_failures_) accumulate_failure(r.failures, s, base, 0, p);
            break;
          case EK::Success:
            accumulate(r.entries, e.target, p);
            successes.add(e.target, segments_.prepend(PathStep{base, e.target}, 0), 0, p);
            break;
          case EK::Stay:
          case EK::Move: {
            const bool move = e.kind == EK::Move;
            const bool switched = with_roles && e.role != own;
            StateId next = move ? e.target : s;
            if (move) accumulate(r.entries, next, p);
            if (switched) {
              --next_roles[static_cast<std::size_t>(own)];
              ++next_roles[static_cast<std::size_t>(e.role)];
            }
            // A reference: the memo is a deque, which keeps its elements in place as it grows.
            const ApplyResult<Scalar>& sub = apply(next, next_roles.data(), rest);
            if (switched) {
              ++next_roles[static_cast<std::size_t>(own)];
              --next_roles[static_cast<std::size_t>(e.role)];
            }
            // The sub-round's segments start at `next`; a move here comes first.
            auto lift = [&](int seg) { return move ? segments_.prepend(PathStep{base, next}, seg) : seg; };
            auto moved = [&](int m) { return switched ? moves_.add(m, act, e.role) : m; };
            for (const auto& x : sub.end) ends.add(x.state, lift(x.segment), moved(x.moves), Scalar(p * x.p));
            for (const auto& x : sub.success) successes.add(x.state, lift(x.segment), 0, Scalar(p * x.p));
            for (const auto& [st, q] : sub.entries) accumulate(r.entries, st, Scalar(p * q));
            r.failure += p * sub.failure;
            if (track_failures_)
              for (const auto& f : sub.failures) accumulate_failure(r.failures, f.at, f.act, lift(f.segment), Scalar(p * f.p));
            break;
          }
        }
      }
    }
  }
  // Indexed only now: the recursion above inserts into memo_index_, which may move its values.
  ApplyResult<Scalar> kept;
  kept.failure = r.failure;
  if constexpr (std::is_trivially_destructible_v<Scalar>) {
    kept.end = keep(r.end);
    kept.success = keep(r.success);
    kept.entries = keep(r.entries);
    kept.failures = keep(r.failures);
  } else {
    const ApplyDraft<Scalar>& d = drafts_.emplace_back(std::move(r));  // a deque: it stays in place
    kept.end = d.end;
    kept.success = d.success;
    kept.entries = d.entries;
    kept.failures = d.failures;
  }
  memo_.push_back(std::move(kept));
  memo_index_[own_key] = static_cast<std::uint32_t>(memo_.size());
  return memo_.back();
}

template <class Scalar>
template <class T>
std::span<const T> ApplyStage<Scalar>::keep(const std::vector<T>& v) {
  static_assert(std::is_trivially_destructible_v<T>);
  if (v.empty()) return {};
  T* at = static_cast<T*>(arena_.allocate(v.size() * sizeof(T), alignof(T)));
  std::uninitialized_copy(v.begin(), v.end(), at);
  return {at, v.size()};
}

template class EffectTable<double>;
template class EffectTable<mpq_class>;
template class EffectTable<Dual>;
template class EffectTable<Interval>;
template class EffectTable<RatFun>;
template class ApplyStage<double>;
template class ApplyStage<mpq_class>;
template class ApplyStage<Dual>;
template class ApplyStage<Interval>;
template class ApplyStage<RatFun>;

}  // namespace mrsc
