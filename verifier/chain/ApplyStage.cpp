// The apply stage (docs/semantics.md step 5) by exact recursion over the remaining multiset of
// actions: a uniformly random order is "draw the next action uniformly from those left".
#include "verifier/chain/ApplyStage.hpp"

#include "verifier/chain/Dual.hpp"

#include <algorithm>

namespace mrsc {

template <class Scalar>
EffectTable<Scalar>::EffectTable(const Model& model) : model_(model) {}

template <class Scalar>
const std::vector<Effect<Scalar>>& EffectTable<Scalar>::of(StateId s, ActionId a) {
  std::uint64_t key = (static_cast<std::uint64_t>(s) << 32) | static_cast<std::uint32_t>(a);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  std::vector<Effect<Scalar>> out;
  auto add = [&](typename Effect<Scalar>::Kind kind, StateId target, const Scalar& p) {
    if (is_zero(p)) return;
    for (auto& e : out)
      if (e.kind == kind && e.target == target) {
        e.p += p;
        return;
      }
    out.push_back(Effect<Scalar>{kind, target, p});
  };
  using K = typename Effect<Scalar>::Kind;
  const ActionEffect* listed = model_.world.P.find(s, a);
  if (!listed) {
    add(model_.world.P.unlisted == UnlistedPolicy::Fail ? K::Failure : K::Stay, -1, Scalar(1));
  } else {
    for (const Outcome& o : listed->outcomes) {
      Scalar p = prob<Scalar>(o.p);
      switch (o.kind) {
        case Outcome::Kind::Stay: add(K::Stay, -1, p); break;
        case Outcome::Kind::Fail: add(K::Failure, -1, p); break;
        case Outcome::Kind::Task:
          if (o.target == s) add(K::Stay, -1, p);
          else if (!model_.task.is_edge(s, o.target)) add(K::Failure, -1, p);  // leaves the task (Section 3.3)
          else if (model_.task.is_terminal(o.target)) add(K::Success, o.target, p);
          else add(K::Move, o.target, p);
          break;
      }
    }
  }
  return cache_.emplace(key, std::move(out)).first->second;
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
std::size_t ApplyStage<Scalar>::KeyHash::operator()(const std::vector<std::uint32_t>& v) const noexcept {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint32_t x : v) {
    h ^= x;
    h *= 1099511628211ull;
  }
  return static_cast<std::size_t>(h ^ (h >> 29));
}

template <class Scalar>
ApplyStage<Scalar>::ApplyStage(const Model& model, EffectTable<Scalar>& effects, SegmentTable& segments,
                               std::vector<ActionId> action_of_act, bool track_failures)
    : model_(model), effects_(effects), segments_(segments), action_of_act_(std::move(action_of_act)), track_failures_(track_failures) {}

namespace {


template <class Scalar>
void accumulate_end(std::vector<RoundEnd<Scalar>>& into, StateId s, int segment, const Scalar& p) {
  for (auto& e : into)
    if (e.state == s && e.segment == segment) {
      e.p += p;
      return;
    }
  into.push_back(RoundEnd<Scalar>{s, segment, p});
}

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
const ApplyResult<Scalar>& ApplyStage<Scalar>::apply(StateId s, const std::vector<std::pair<int, std::uint32_t>>& K) {
  std::vector<std::uint32_t> key;
  key.reserve(1 + 2 * K.size());
  key.push_back(static_cast<std::uint32_t>(s));
  std::uint32_t total = 0;
  for (const auto& [t, c] : K) {
    key.push_back(static_cast<std::uint32_t>(t));
    key.push_back(c);
    total += c;
  }
  auto found = memo_.find(key);
  if (found != memo_.end()) return found->second;

  ApplyResult<Scalar> r;
  r.failure = Scalar(0);
  if (total == 0) {
    r.end.push_back(RoundEnd<Scalar>{s, 0, Scalar(1)});
  } else {
    using EK = typename Effect<Scalar>::Kind;
    for (std::size_t i = 0; i < K.size(); ++i) {
      // The next action applied is one of the K_t robots of act type t: probability K_t / |K|.
      Scalar pick = Scalar(K[i].second) / Scalar(total);
      std::vector<std::pair<int, std::uint32_t>> rest = K;
      if (--rest[i].second == 0) rest.erase(rest.begin() + static_cast<long>(i));
      int act = K[i].first;
      // Copy: the recursion below may insert into the effect cache.
      std::vector<Effect<Scalar>> effects = effects_.of(s, action_of_act_[static_cast<std::size_t>(act)]);
      for (const auto& e : effects) {
        Scalar p = pick * e.p;
        switch (e.kind) {
          case EK::Failure:
            r.failure += p;
            if (track_failures_) accumulate_failure(r.failures, s, act, 0, p);
            break;
          case EK::Success:
            accumulate(r.entries, e.target, p);
            accumulate_end(r.success, e.target, segments_.prepend(PathStep{act, e.target}, 0), p);
            break;
          case EK::Stay:
          case EK::Move: {
            const bool move = e.kind == EK::Move;
            StateId next = move ? e.target : s;
            if (move) accumulate(r.entries, next, p);
            ApplyResult<Scalar> sub = apply(next, rest);  // copy: the memo may rehash
            // The sub-round's segments start at `next`; a move here comes first.
            auto lift = [&](int seg) { return move ? segments_.prepend(PathStep{act, next}, seg) : seg; };
            for (const auto& x : sub.end) accumulate_end(r.end, x.state, lift(x.segment), Scalar(p * x.p));
            for (const auto& x : sub.success) accumulate_end(r.success, x.state, lift(x.segment), Scalar(p * x.p));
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
  return memo_.emplace(std::move(key), std::move(r)).first->second;
}

template class EffectTable<double>;
template class EffectTable<mpq_class>;
template class EffectTable<Dual>;
template class ApplyStage<double>;
template class ApplyStage<mpq_class>;
template class ApplyStage<Dual>;

}  // namespace mrsc
