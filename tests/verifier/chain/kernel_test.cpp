// Properties of the compiled chain itself: each round is a distribution, the O(N) walk and the
// multinomial path agree exactly, and the --max-states guard stops the build with the numbers.
#include "mrsc/model/Errors.hpp"
#include "mrsc/model/StopCondition.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "support/RandomModel.hpp"
#include "support/TestScale.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <chrono>
#include <cstring>
#include <map>
#include <tuple>
#include <type_traits>

using namespace mrsc;

namespace {

std::string example(const char* name) { return std::string(MRSC_SOURCE_DIR) + "/examples/" + name; }

template <class Scalar>
Scalar row_total(const AbsorbingChain<Scalar>& c, int i) {
  Scalar t = c.to_success[static_cast<std::size_t>(i)] + c.to_failure[static_cast<std::size_t>(i)];
  for (auto k = c.transitions.begin[static_cast<std::size_t>(i)]; k < c.transitions.begin[static_cast<std::size_t>(i) + 1]; ++k)
    t += c.transitions.value[static_cast<std::size_t>(k)];
  return t;
}

// A chain by state names rather than build order: (task state, counts) -> its row.
struct Row {
  mpq_class success, failure;
  std::map<std::vector<std::uint32_t>, mpq_class> to;
  std::map<StateId, mpq_class> entries;
  bool operator==(const Row&) const = default;
};
std::map<std::vector<std::uint32_t>, Row> canonical(const AbsorbingChain<mpq_class>& c) {
  auto key = [&](int i) {
    std::vector<std::uint32_t> k{static_cast<std::uint32_t>(c.task_state[static_cast<std::size_t>(i)])};
    k.insert(k.end(), c.counts_of(i), c.counts_of(i) + c.istates);
    return k;
  };
  std::map<std::vector<std::uint32_t>, Row> out;
  for (int i = 0; i < c.size(); ++i) {
    Row r;
    r.success = c.to_success[static_cast<std::size_t>(i)];
    r.failure = c.to_failure[static_cast<std::size_t>(i)];
    for (auto k = c.transitions.begin[static_cast<std::size_t>(i)]; k < c.transitions.begin[static_cast<std::size_t>(i) + 1]; ++k)
      r.to[key(c.transitions.index[static_cast<std::size_t>(k)])] += c.transitions.value[static_cast<std::size_t>(k)];
    for (auto k = c.entries.begin[static_cast<std::size_t>(i)]; k < c.entries.begin[static_cast<std::size_t>(i) + 1]; ++k)
      r.entries[c.entries.index[static_cast<std::size_t>(k)]] += c.entries.value[static_cast<std::size_t>(k)];
    out[key(i)] = r;
  }
  return out;
}

// Two chains are the same if they have the same states and every probability is equal.
void require_same_chain(const AbsorbingChain<mpq_class>& a, const AbsorbingChain<mpq_class>& b) {
  REQUIRE(a.size() == b.size());
  CHECK(canonical(a) == canonical(b));
}

// Where two vectors first differ (bits, for doubles), or -1: a failure names a position, not the
// vectors (Catch2 spends minutes printing two vectors of an 11 000-state chain).
template <class T, class Alloc>
std::int64_t first_difference(const std::vector<T, Alloc>& a, const std::vector<T, Alloc>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t k = 0; k < n; ++k) {
    bool same;
    if constexpr (std::is_same_v<T, double>) same = std::memcmp(&a[k], &b[k], sizeof(double)) == 0;
    else same = a[k] == b[k];
    if (!same) return static_cast<std::int64_t>(k);
  }
  return a.size() == b.size() ? -1 : static_cast<std::int64_t>(n);
}

// A probability as something == compares bit for bit (a double by its bits).
template <class Scalar>
auto exact(const Scalar& x) {
  if constexpr (std::is_same_v<Scalar, double>) return std::bit_cast<std::uint64_t>(x);
  else return x;
}

// The bookkeeping of a chain that tracks moves (--explain, query), the same ids included: each
// state's moves, successes and failure sources, the segments of moves, the sent(c) labels.
template <class Scalar>
void require_identical_tracking(const AbsorbingChain<Scalar>& a, const AbsorbingChain<Scalar>& b) {
  auto moves = [](const AbsorbingChain<Scalar>& c) {
    std::vector<std::tuple<int, int, decltype(exact(Scalar{}))>> v;
    for (const auto& m : c.moves) v.emplace_back(m.to, m.segment, exact(m.p));
    return v;
  };
  auto successes = [](const AbsorbingChain<Scalar>& c) {
    std::vector<std::tuple<StateId, int, decltype(exact(Scalar{})), int, std::uint32_t>> v;
    for (const auto& e : c.successes) v.emplace_back(e.state, e.segment, exact(e.p), e.moves, e.sent);
    return v;
  };
  auto failures = [](const AbsorbingChain<Scalar>& c) {
    std::vector<std::tuple<StateId, int, int, decltype(exact(Scalar{})), std::uint32_t>> v;
    for (const auto& f : c.failure_sources) v.emplace_back(f.at, f.act, f.segment, exact(f.p), f.sent);
    return v;
  };
  CHECK(first_difference(a.move_begin, b.move_begin) == -1);
  CHECK(first_difference(moves(a), moves(b)) == -1);
  CHECK(first_difference(a.success_begin, b.success_begin) == -1);
  CHECK(first_difference(successes(a), successes(b)) == -1);
  CHECK(first_difference(a.failure_begin, b.failure_begin) == -1);
  CHECK(first_difference(failures(a), failures(b)) == -1);
  CHECK(first_difference(a.segments, b.segments) == -1);
  CHECK(first_difference(a.sent, b.sent) == -1);
}

// The same chain in the same build order: states, counts, rows (index and value), ends, and what it
// tracks.
template <class Scalar>
void require_identical(const AbsorbingChain<Scalar>& a, const AbsorbingChain<Scalar>& b) {
  REQUIRE(a.size() == b.size());
  CHECK(a.initial == b.initial);
  CHECK(first_difference(a.task_state, b.task_state) == -1);
  CHECK(first_difference(a.counts, b.counts) == -1);
  for (auto [name, x, y] : {std::tuple{"transitions", &a.transitions, &b.transitions}, {"success_at", &a.success_at, &b.success_at},
                            {"entries", &a.entries, &b.entries}}) {
    INFO(name);
    CHECK(first_difference(x->begin, y->begin) == -1);
    CHECK(first_difference(x->index, y->index) == -1);
    CHECK(first_difference(x->value, y->value) == -1);
  }
  CHECK(first_difference(a.to_success, b.to_success) == -1);
  CHECK(first_difference(a.to_failure, b.to_failure) == -1);
  CHECK(a.kernel.iid_rounds == b.kernel.iid_rounds);
  CHECK(a.kernel.multinomial_rounds == b.kernel.multinomial_rounds);
  CHECK(a.kernel.compositions == b.kernel.compositions);
  require_identical_tracking(a, b);
}

// A LimitError's message without its time ("in 0.0123 s"), which no two runs share.
std::string untimed_limit(const Model& m, BuildOptions o) {
  try {
    build_chain<double>(m, o);
  } catch (const LimitError& e) {
    std::string w = e.what();
    const auto at = w.find(" in ");
    const auto end = w.find(" s", at);
    return at == std::string::npos || end == std::string::npos ? w : w.erase(at, end + 2 - at);
  }
  return "no LimitError";
}

}  // namespace

TEST_CASE("a chain built on several threads is the one-thread chain, state for state and bit for bit", "[chain][threads]") {
  auto with = [](int threads) {
    BuildOptions o;
    o.threads = threads;
    o.share_after_seconds = 0;  // every batch shared, however quick its rounds
    return o;
  };
  // Random models built with options(T) on 1, 2 and 3 threads; every fourth also in rationals.
  auto random_models_agree = [](auto options) {
    test::RandomModelOptions big;
    big.robots = 6;  // dozens of states: several batches, each shared by the threads
    for (std::uint64_t seed = 0; seed < 24; ++seed) {
      INFO("seed " << seed);
      const Model m = test::random_model(seed, big);
      const auto one = build_chain<double>(m, options(1));
      require_identical(one, build_chain<double>(m, options(2)));
      require_identical(one, build_chain<double>(m, options(3)));
      if (seed % 4 == 0) require_identical(build_chain<mpq_class>(m, options(1)), build_chain<mpq_class>(m, options(2)));
    }
  };
  SECTION("random models, doubles and rationals") { random_models_agree(with); }
  SECTION("Task 1 with Table 5.2's controller at 4 robots") {
    Model m = read_model_file(example("construction/task1-dact-is-nocomm.yaml")).model;
    m.robots = 4;
    const auto one = build_chain<double>(m, with(1));
    REQUIRE(one.size() > 100);
    require_identical(one, build_chain<double>(m, with(2)));
    require_identical(one, build_chain<double>(m, with(3)));
  }
  SECTION("the multi-foraging example at 10 robots (a population world: act types carry roles)") {
    // Act types once numbered in the order a kernel first met them; the apply stage takes acts in
    // that order, so a helper's kernel summed in another order and found new states in another
    // (the 11 210-state chain showed it in 3 builds of 3). Under the sanitizers that chain takes
    // 55 s, most of that tree's run: there the 85-state controller with messages, the same
    // population-world paths on two threads, is what the memory checks look at.
    const Model m = read_model_file(example(test::sanitized ? "foraging/dact-nois-comm.yaml" : "foraging/dact-nois-nocomm.yaml")).model;
    const auto one = build_chain<double>(m, with(1));
    REQUIRE(one.size() > (test::sanitized ? 50 : 10000));
    require_identical(one, build_chain<double>(m, with(2)));
  }
  SECTION("with its moves tracked (--explain, query), segment ids and all") {
    // The kernels number segments of moves in the order each met them, so a helper's ids are not
    // the main kernel's; the builder numbers them again as it commits, which is state order.
    auto tracked = [&](int threads) {
      BuildOptions o = with(threads);
      o.track_rules = true;
      return o;
    };
    random_models_agree(tracked);
    Model task1 = read_model_file(example("construction/task1-dact-is-nocomm.yaml")).model;
    task1.robots = 4;
    const auto one = build_chain<double>(task1, tracked(1));
    REQUIRE(one.segments.size() > 10);
    require_identical(one, build_chain<double>(task1, tracked(2)));
    // A population world, with the messages sent recorded (sent(c) of mrsc query).
    const Model f = read_model_file(example("foraging/dact-nois-comm.yaml")).model;
    BuildOptions o = tracked(1);
    o.track_sent = {0};
    const auto f1 = build_chain<double>(f, o);
    REQUIRE(f1.segments.size() > 1);
    o.threads = 2;
    require_identical(f1, build_chain<double>(f, o));
  }
  SECTION("the --max-states message is the one-thread message, from the builder's guard and from the one inside a round") {
    Model m = read_model_file(example("construction/task1-dact-is-nocomm.yaml")).model;
    m.robots = 6;
    for (std::uint64_t max : {std::uint64_t{40}, std::uint64_t{300}}) {
      BuildOptions o = with(1);
      o.max_states = max;
      const std::string one = untimed_limit(m, o);
      CHECK_THAT(one, Catch::Contains("more than --max-states"));
      for (int t : {2, 3}) {
        o.threads = t;
        CHECK(untimed_limit(m, o) == one);
      }
    }
    Model f = read_model_file(example("foraging/dact-is-nocomm.yaml")).model;
    BuildOptions o = with(1);
    o.max_states = 5;
    const std::string one = untimed_limit(f, o);
    CHECK_THAT(one, Catch::Contains("that alone leads to more states than that"));
    o.threads = 2;
    CHECK(untimed_limit(f, o) == one);
  }
}

TEST_CASE("every round of every random model is an exact probability distribution", "[chain]") {
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    Model m = test::random_model(seed);
    auto c = build_chain<mpq_class>(m, {});
    for (int i = 0; i < c.size(); ++i) {
      INFO("seed " << seed << " state " << describe_state(m, c, i));
      CHECK(row_total(c, i) == 1);
    }
  }
}

TEST_CASE("the one-active-class walk and the multinomial path give the same chain exactly", "[chain]") {
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    INFO("seed " << seed);
    Model m = test::random_model(seed);
    BuildOptions walk, multinomial;
    multinomial.iid_path = false;
    auto a = build_chain<mpq_class>(m, walk);
    auto b = build_chain<mpq_class>(m, multinomial);
    require_same_chain(a, b);
    CHECK(b.kernel.iid_rounds <= a.kernel.iid_rounds);
  }
}

TEST_CASE("attributing failures to rules splits each round's failure exactly", "[chain]") {
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    INFO("seed " << seed);
    Model m = test::random_model(seed);
    BuildOptions tracked;
    tracked.track_rules = true;
    auto plain = build_chain<mpq_class>(m, {});
    auto c = build_chain<mpq_class>(m, tracked);
    REQUIRE(c.size() == plain.size());
    CHECK(canonical(c) == canonical(plain));  // tracking changes nothing but the bookkeeping
    for (int i = 0; i < c.size(); ++i) {
      mpq_class sum(0);
      for (auto k = c.failure_begin[static_cast<std::size_t>(i)]; k < c.failure_begin[static_cast<std::size_t>(i) + 1]; ++k) {
        const auto& f = c.failure_sources[static_cast<std::size_t>(k)];
        CHECK(f.act >= 0);
        CHECK(f.act < static_cast<int>(m.controller->act.size()));
        sum += f.p;
      }
      CHECK(sum == c.to_failure[static_cast<std::size_t>(i)]);
      // The recorded moves are exactly the transitions that change the task state, and each ends
      // where its last step entered.
      mpq_class moving(0), recorded(0);
      for (auto k = c.transitions.begin[static_cast<std::size_t>(i)]; k < c.transitions.begin[static_cast<std::size_t>(i) + 1]; ++k)
        if (c.task_state[static_cast<std::size_t>(c.transitions.index[static_cast<std::size_t>(k)])] != c.task_state[static_cast<std::size_t>(i)])
          moving += c.transitions.value[static_cast<std::size_t>(k)];
      for (auto k = c.move_begin[static_cast<std::size_t>(i)]; k < c.move_begin[static_cast<std::size_t>(i) + 1]; ++k) {
        const auto& mv = c.moves[static_cast<std::size_t>(k)];
        recorded += mv.p;
        const auto& steps = c.segments[static_cast<std::size_t>(mv.segment)];
        REQUIRE_FALSE(steps.empty());
        CHECK(steps.back().entered == c.task_state[static_cast<std::size_t>(mv.to)]);
      }
      CHECK(moving == recorded);
    }
  }
}

TEST_CASE("a stateless controller has one chain state per reachable task state, whatever N", "[chain]") {
  Model m = read_model_file(example("aliasing/stateless.yaml")).model;
  for (int n : {1, 2, 10, 1000}) {
    m.robots = n;
    auto c = build_chain<double>(m, {});
    CHECK(c.size() <= m.state_count());
    CHECK(c.istates == 1);
  }
}

TEST_CASE("the --max-states guard stops the build with the number reached and the growth so far", "[chain]") {
  Model m = read_model_file(example("aliasing/internal-state.yaml")).model;
  m.robots = 30;
  BuildOptions o;
  o.max_states = 10;
  try {
    build_chain<double>(m, o);
    FAIL("no LimitError");
  } catch (const LimitError& e) {
    std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("more than --max-states 10 states"));
    CHECK_THAT(what, Catch::Contains("States so far per task state: S0"));
    CHECK_THAT(what, Catch::Contains("Raise --max-states"));
  }
}

TEST_CASE("the guards work inside one round: --max-states on its successors, the stop condition while it is enumerated (issue 12, defect 8)", "[chain]") {
  SECTION("a single round with more successors than --max-states stops in that round") {
    Model f = read_model_file(example("foraging/dact-is-nocomm.yaml")).model;  // 40 robots: the first round has dozens of successors
    BuildOptions o;
    o.max_states = 5;
    try {
      build_chain<double>(f, o);
      FAIL("no LimitError");
    } catch (const LimitError& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains("more than --max-states 5 states: stopped after reaching 1 states (0 explored)"));
      CHECK_THAT(std::string(e.what()), Catch::Contains("in a round from task state 'S1' that alone leads to more states than that"));
    }
  }
  Model m = read_model_file(example("construction/task1-dact-is-nocomm.yaml")).model;
  SECTION("a round too big to finish is stopped from inside by the time limit, with a StoppedError") {
    m.robots = 1000000;  // one round takes hours
    StopCondition stop;
    stop.set_time_limit(0.2);
    BuildOptions o;
    o.stop = &stop;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      build_chain<double>(m, o);
      FAIL("no StoppedError");
    } catch (const StoppedError& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains("inside one round"));
    }
    // Not a timing test: without the poll inside the round this would not return for hours.
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::minutes(5));
  }
  SECTION("the guard inside a lumped round counts chain states: exactly enough states is never refused") {
    // Task 1 is lumped (internal states that act alike), so the kernel counts successors by the
    // chain's lumped keys. With 1000 robots S3's walk counts its internal states: 1001 count vectors,
    // of which ~800 keep a probability that double does not round to 0 (the others are not states).
    const AbsorbingChain<double> full = build_chain<double>(m, BuildOptions{});
    BuildOptions o;
    o.max_states = static_cast<std::uint64_t>(full.size());
    CHECK(build_chain<double>(m, o).size() == full.size());
    m.robots = 1000;
    o.max_states = 700;
    try {
      build_chain<double>(m, o);
      FAIL("no LimitError");
    } catch (const LimitError& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains("in a round from task state 'S3' that alone leads to more states than that "
                                                        "(stopped inside the round after finding 701 distinct successors)"));
    }
    o.max_states = 1000;  // more than the round's real successors: the chain goes on until its own states pass it
    try {
      build_chain<double>(m, o);
      FAIL("no LimitError");
    } catch (const LimitError& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains("stopped after reaching 1000 states (3 explored)"));
      CHECK(std::string(e.what()).find("in a round from task state 'S3'") == std::string::npos);
    }
  }
}

TEST_CASE("a chain that would not fit in memory stops with a LimitError that says how big it got", "[chain]") {
  Model m = read_model_file(example("aliasing/internal-state.yaml")).model;
  m.robots = 200;
  BuildOptions o;
  o.max_memory = 200'000;  // bytes: a few hundred states of this chain
  try {
    build_chain<double>(m, o);
    FAIL("no LimitError");
  } catch (const LimitError& e) {
    std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("the chain does not fit in memory"));
    CHECK_THAT(what, Catch::Contains("transitions"));
    CHECK_THAT(what, Catch::Contains("use mrsc simulate"));
  }
  o.max_memory = 0;  // no budget: the same chain builds
  CHECK(build_chain<double>(m, o).size() > 200);
}

TEST_CASE("the memory estimate grows with states, transitions and the width of a probability", "[chain]") {
  CHECK(chain_memory_estimate(1000, 0, 3, 8) < chain_memory_estimate(2000, 0, 3, 8));
  CHECK(chain_memory_estimate(1000, 1000, 3, 8) < chain_memory_estimate(1000, 2000, 3, 8));
  CHECK(chain_memory_estimate(1000, 1000, 3, 8) < chain_memory_estimate(1000, 1000, 3, 64));
  // 1e6 transitions of doubles take at least their 12 MB.
  CHECK(chain_memory_estimate(0, 1'000'000, 3, 8) >= 12'000'000);
  CHECK(default_chain_memory_budget() > 0);  // this machine's memory is known
}

TEST_CASE("a chain build polls its stop condition and reports how far it got (issue 12, defect 8)", "[chain][stop]") {
  StopCondition::reset_signals();
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/tracker/tracker8.yaml").model;
  m.robots = 16;
  StopCondition stop;
  stop.set_time_limit(0.2);
  std::vector<std::string> seen;
  stop.set_progress([&](const Progress& p, double s) { seen.push_back(describe(p, s)); }, 0.05);
  BuildOptions b;
  b.lump = false;
  b.stop = &stop;
  try {
    build_chain<double>(m, b);
    FAIL("the build ran past its time limit");
  } catch (const StoppedError& e) {
    CHECK(e.why() == StoppedError::Why::TimeLimit);
    CHECK_THAT(e.what(), Catch::Contains("while building the chain") && Catch::Contains("states explored"));
  }
  CHECK_FALSE(seen.empty());
  CHECK_THAT(seen.back(), Catch::StartsWith("building the chain: "));
}

TEST_CASE("the chain's big arrays keep every element as they grow into huge-page mappings", "[chain]") {
  // BigVector (util/HugePages.hpp): below 1 MB the heap, past it 2 MB-aligned mappings of its own;
  // growth, copies, moves and swaps across the threshold must leave the contents as they were.
  BigVector<int> v;
  for (int i = 0; i < 600'000; ++i) v.push_back(i * 7);  // 2.4 MB: grown from the heap into mappings
  REQUIRE(v.size() == 600'000u);
  bool same = true;
  for (int i = 0; i < 600'000; ++i) same = same && v[static_cast<std::size_t>(i)] == i * 7;
  CHECK(same);
  if (huge_pages::kSupported) CHECK(reinterpret_cast<std::uintptr_t>(v.data()) % huge_pages::kPage == 0);
  BigVector<int> copy = v, small{1, 2, 3};
  CHECK(copy == v);
  small.swap(copy);
  CHECK(small == v);
  CHECK(copy == BigVector<int>{1, 2, 3});
  BigVector<int> moved = std::move(small);
  CHECK(moved == v);
  moved.resize(10);
  moved.shrink_to_fit();  // back to the heap
  CHECK(moved == BigVector<int>(v.begin(), v.begin() + 10));
}
