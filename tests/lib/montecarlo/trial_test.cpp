// Single trials of docs/semantics.md: reproducible from (seed, trial index), the worked example's
// mid-round reach, terminal start, timeouts, non-edge targets, `stay`, and fall-through order.
#include "support/AliasingModels.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/montecarlo/CompiledModel.hpp"
#include "mrsc/montecarlo/Random.hpp"
#include "mrsc/montecarlo/Trial.hpp"
#include "support/ModelBuilder.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <set>

using namespace mrsc;
using namespace mrsc::mc;
using mrsc::test::q;

namespace {

bool same(const TrialRecord& a, const TrialRecord& b) {
  return a.outcome == b.outcome && a.rounds == b.rounds && a.terminal == b.terminal && a.reached == b.reached &&
         a.stuck == b.stuck;
}

}  // namespace

TEST_CASE("a trial is a function of the seed and the trial index only", "[trial]") {
  const CompiledModel c = compile(test::internal_state(3));
  TrialRunner runner(c);
  int differ_by_index = 0, differ_by_seed = 0;
  for (std::uint64_t i = 0; i < 200; ++i) {
    const TrialRecord once = run_trial(c, 7, i, 1000);
    CHECK(same(once, run_trial(c, 7, i, 1000)));
    // A runner reused after other trials gives the same record as a fresh one.
    const auto summary = runner.run(7, i, 1000);
    CHECK(summary.outcome == once.outcome);
    CHECK(summary.rounds == once.rounds);
    CHECK(runner.reached() == once.reached);
    differ_by_index += !same(once, run_trial(c, 7, i + 1, 1000));
    differ_by_seed += !same(once, run_trial(c, 8, i, 1000));
  }
  CHECK(differ_by_index > 50);
  CHECK(differ_by_seed > 50);
}

TEST_CASE("the random streams of neighbouring trials and seeds are unrelated", "[trial]") {
  // The first words of streams (s, i), (s, i + 1), (s + 1, i) must not repeat one another.
  std::set<std::uint64_t> seen;
  for (std::uint64_t s = 0; s < 20; ++s)
    for (std::uint64_t i = 0; i < 500; ++i) {
      Xoshiro256 r = trial_stream(s, i);
      CHECK(seen.insert(r.next()).second);
    }
  Xoshiro256 r = trial_stream(1, 0);
  int below[5] = {};
  for (int k = 0; k < 50000; ++k) ++below[r.below(5)];
  for (int b : below) CHECK(std::abs(b - 10000) < 500);  // about 5.5 standard deviations
}

TEST_CASE("the worked example: two stateless robots end in round 1, and a success passes S1 within it", "[trial]") {
  const Model m = test::stateless(2);
  const CompiledModel c = compile(m);
  const StateId s0 = test::state(m, "S0"), s1 = test::state(m, "S1"), s2 = test::state(m, "S2");
  int successes = 0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const TrialRecord r = run_trial(c, 1, i, 100);
    REQUIRE(r.outcome != TrialOutcome::Timeout);
    CHECK(r.rounds == 1);
    CHECK(r.reached.front() == s0);
    if (r.outcome == TrialOutcome::Success) {
      ++successes;
      CHECK(r.terminal == s2);
      CHECK(r.reached == std::vector<StateId>{s0, s1, s2});
    } else {
      CHECK_FALSE(r.terminal);
      CHECK(std::find(r.reached.begin(), r.reached.end(), s2) == r.reached.end());
    }
  }
  CHECK(successes > 0);
}

TEST_CASE("a terminal start state is a success in zero rounds", "[trial]") {
  Model m = test::ModelBuilder().state("S0").start("S1").terminal("S1").edge("S0", "S1")
                .observe("S0", "<x>", q("1")).outcome("S0", "<a>", "S1", q("1"))
                .act_rule("<x>", "*", {}, "<a>", q("1")).build();
  const TrialRecord r = run_trial(m, 1, 0, 10);
  CHECK(r.outcome == TrialOutcome::Success);
  CHECK(r.rounds == 0);
  CHECK(r.terminal == test::state(m, "S1"));
  CHECK(r.reached == std::vector<StateId>{test::state(m, "S1")});
}

TEST_CASE("a trial that can never end times out, and is recognised as stuck", "[trial]") {
  // One robot with the communication controller: <b> needs c0, sent only on <z>, so in S1 nothing
  // can ever act.
  const Model m = test::communication(1);
  const CompiledModel c = compile(m);
  CHECK(c.dead[static_cast<std::size_t>(test::state(m, "S1"))]);
  CHECK_FALSE(c.dead[static_cast<std::size_t>(test::state(m, "S0"))]);
  for (std::uint64_t i = 0; i < 100; ++i) {
    const TrialRecord r = run_trial(c, 3, i, 100000);
    CHECK(r.outcome == TrialOutcome::Timeout);
    CHECK(r.stuck);
    CHECK(r.rounds == 100000);
    CHECK(r.reached == std::vector<StateId>{test::state(m, "S0"), test::state(m, "S1")});
  }
  // With two robots the same state is not dead: one robot can send c0 while another sees <x>.
  CHECK_FALSE(compile(test::communication(2)).dead[static_cast<std::size_t>(test::state(m, "S1"))]);
}

TEST_CASE("a trial not ended after max rounds is a timeout, not stuck", "[trial]") {
  // One robot with internal state needs <y>, then <z>, then <x>: never within one round.
  const CompiledModel c = compile(test::internal_state(1));
  for (std::uint64_t i = 0; i < 200; ++i) {
    const TrialRecord r = run_trial(c, 1, i, 2);
    CHECK(r.outcome == TrialOutcome::Timeout);
    CHECK_FALSE(r.stuck);
    CHECK(r.rounds == 2);
  }
  CHECK_THROWS_AS(run_trial(c, 1, 0, 0), InputError);
}

TEST_CASE("a move to a task state that is not a child fails and does not reach it", "[trial]") {
  Model m = test::ModelBuilder().state("S0").state("S1").terminal("S2").edge("S0", "S1").edge("S1", "S2")
                .observe("S0", "<x>", q("1")).outcome("S0", "<a>", "S2", q("1")).observe("S1", "<x>", q("1"))
                .act_rule("<x>", "*", {}, "<a>", q("1")).build();
  const TrialRecord r = run_trial(m, 1, 0, 10);
  CHECK(r.outcome == TrialOutcome::Failure);
  CHECK(r.rounds == 1);
  CHECK(r.reached == std::vector<StateId>{test::state(m, "S0")});
}

TEST_CASE("stay, a move to the state itself and unlisted actions under `stay` change nothing", "[trial]") {
  // <s> stays, <t> targets S0 itself, <u> is unlisted (policy stay); only <a> (on <y>) moves on.
  Model m = test::ModelBuilder().unlisted(UnlistedPolicy::Stay).state("S0").terminal("S1").edge("S0", "S1")
                .observe("S0", "<x>", q("3/4")).observe("S0", "<y>", q("1/4"))
                .outcome("S0", "<s>", "stay", q("1")).outcome("S0", "<t>", "S0", q("1"))
                .outcome("S0", "<a>", "S1", q("1"))
                .act_rule("<x>", "*", {}, "<s>", q("1/3")).act_rule("<x>", "*", {}, "<t>", q("1/2"))
                .act_rule("<x>", "*", {}, "<u>", q("1")).act_rule("<y>", "*", {}, "<a>", q("1"))
                .robots(3).build();
  for (std::uint64_t i = 0; i < 500; ++i) {
    const TrialRecord r = run_trial(m, 5, i, 100000);
    REQUIRE(r.outcome == TrialOutcome::Success);
    CHECK(r.reached.size() == 2);
  }
}

TEST_CASE("an action is applied in the current state, which earlier actions of the round changed", "[trial]") {
  // Three robots always see <x> and do <a>; <a> moves S0 -> S1 -> S2 -> S3 (terminal): success in
  // round 1 through every state, only possible if each action sees the state the previous one made.
  Model m = test::ModelBuilder().robots(3).state("S0").state("S1").state("S2").terminal("S3")
                .edge("S0", "S1").edge("S1", "S2").edge("S2", "S3")
                .observe("S0", "<x>", q("1")).observe("S1", "<x>", q("1")).observe("S2", "<x>", q("1"))
                .outcome("S0", "<a>", "S1", q("1")).outcome("S1", "<a>", "S2", q("1")).outcome("S2", "<a>", "S3", q("1"))
                .act_rule("<x>", "*", {}, "<a>", q("1")).build();
  const TrialRecord r = run_trial(m, 1, 0, 10);
  CHECK(r.outcome == TrialOutcome::Success);
  CHECK(r.rounds == 1);
  CHECK(r.reached.size() == 4);
}

TEST_CASE("a controller-less or malformed model is an input error", "[trial]") {
  Model m = test::stateless(1);
  m.controller.reset();
  CHECK_THROWS_AS(compile(m), InputError);
  Model bad = test::stateless(1);
  bad.controller->act[0].action = 99;
  CHECK_THROWS_AS(compile(bad), InputError);
  Model unfinished = test::stateless(1);
  unfinished.task.terminal.clear();
  CHECK_THROWS_AS(compile(unfinished), InputError);
}

TEST_CASE("a block of trials counts exactly what its trials one by one give", "[trial]") {
  // run_block's folded loop counts reached states as it goes; run() lists them. Folded models with
  // and without messages, a dead state (communication(1)), timeouts (max rounds 2) and a terminal start.
  const Model terminal_start = test::ModelBuilder().state("S0").start("S1").terminal("S1").edge("S0", "S1")
                                   .observe("S0", "<x>", q("1")).outcome("S0", "<a>", "S1", q("1"))
                                   .act_rule("<x>", "*", {}, "<a>", q("1")).build();
  for (const Model& m : {test::stateless(2), test::internal_state(3), test::communication(1), test::communication(2), terminal_start})
    for (const int max_rounds : {2, 1000}) {
      const CompiledModel c = compile(m);
      TrialRunner one(c), block(c);
      TrialCounts expected(c.state_count), got(c.state_count);
      for (std::uint64_t i = 10; i < 410; ++i) add_trial(expected, one.run(5, i, max_rounds), one.reached());
      CHECK(block.run_block(5, 10, 210, max_rounds, got) == 200);
      CHECK(block.run_block(5, 210, 410, max_rounds, got) == 200);  // the marks carry over between blocks
      CHECK(got.to_words() == expected.to_words());
      CHECK(got.trials == 400);
      const std::atomic<bool> stop{true};
      CHECK(block.run_block(5, 0, 100, max_rounds, got, &stop) == 0);
      CHECK(got.trials == 400);
    }
}
