// mpirun -np 2 mrsc simulate / crosscheck / synth / sweep (built with MRSC_MPI): the ranks' output is one process's,
// bit for bit, and a failure on any rank ends every rank with its exit code instead of a hang.
#include "DistributedHelpers.hpp"
#include "LongRunHelpers.hpp"
#include "support/RunMrsc.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <regex>
#include <string>

using mrsc::test::example;
using mrsc::test::quote;
using mrsc::test::run_mrsc;
using mrsc::test::run_mrsc_launched;
using mrsc::test::Scratch;
using mrsc::test::slurp;
using mrsc::test::without_threads_json;
using mrsc::test::without_threads_line;

namespace {

// Open MPI refuses root without these (a container); `timeout` turns a hang into a failure. Open MPI's
// own allocations at start-up are not freed, which the leak checker of the sanitizer build would report.
std::string mpirun(int ranks) {
  return "timeout 120 env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=detect_leaks=0 " +
         quote(MRSC_MPIEXEC) + " -np " + std::to_string(ranks) + " --oversubscribe";
}

}  // namespace

TEST_CASE("mpirun -np 2 simulate prints the single process's output bit for bit", "[cli][mpi]") {
  for (const std::string& run : {example("aliasing/internal-state.yaml") + " --robots 3 --trials 40000 --seed 9 --max-rounds 3",
                                example("aliasing/stateless.yaml") + " --precision 0.02 --seed 4"}) {
    INFO(run);
    const auto one = run_mrsc("simulate " + run + " --threads 1");
    const auto one_json = run_mrsc("simulate " + run + " --threads 1 --json");
    const auto mpi = run_mrsc_launched(mpirun(2), "simulate " + run + " --threads 1");
    const auto mpi_json = run_mrsc_launched(mpirun(2), "simulate " + run + " --threads 2 --json");
    INFO(mpi.err);
    REQUIRE(mpi.code == 0);
    REQUIRE(mpi_json.code == 0);
    CHECK(without_threads_line(mpi.out) == without_threads_line(one.out));
    CHECK(without_threads_json(mpi_json.out) == without_threads_json(one_json.out));
    // Two ranks of one thread are two threads: then every byte is the same.
    CHECK(mpi.out == run_mrsc("simulate " + run + " --threads 2").out);
  }
}

TEST_CASE("mpirun -np 2 crosscheck, and a shard run on 2 ranks, give the single process's numbers", "[cli][mpi]") {
  const std::string run = example("aliasing/internal-state.yaml") + " --robots 3 --trials 30000 --seed 3";
  const auto one = run_mrsc("crosscheck " + run + " --json");
  const auto mpi = run_mrsc_launched(mpirun(2), "crosscheck " + run + " --json");
  INFO(mpi.err);
  REQUIRE(one.code == 0);
  CHECK(mpi.code == 0);
  CHECK(mpi.out == one.out);

  Scratch scratch("mrsc-mpi-test");
  const std::string p0 = scratch.path("p0.json"), p1 = scratch.path("p1.json");
  REQUIRE(run_mrsc("simulate " + run + " --shard 0/2 --out " + quote(p0)).code == 0);
  REQUIRE(run_mrsc_launched(mpirun(2), "simulate " + run + " --shard 1/2 --out " + quote(p1)).code == 0);
  const auto merged = run_mrsc("merge " + quote(p0) + " " + quote(p1) + " --json");
  CHECK(without_threads_json(merged.out) == without_threads_json(run_mrsc("simulate " + run + " --json").out));
}

TEST_CASE("under mpirun a failure on one rank ends every rank with its exit code, reported once", "[cli][mpi]") {
  const std::string model = example("aliasing/internal-state.yaml");
  // Every rank fails alike: one message.
  auto r = run_mrsc_launched(mpirun(2), "simulate /no/such/model.yaml");
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  const std::string message = "/no/such/model.yaml: error: cannot open the file";
  CHECK(r.err.find(message) != std::string::npos);
  CHECK(r.err.find(message) == r.err.rfind(message));
  // Rank 1 alone cannot read its model (mpirun's "A : B" form) while rank 0 runs its trials.
  r = run_mrsc_launched(mpirun(1), "simulate " + model + " --trials 200000 --json : -np 1 MRSC simulate /no/such/model.yaml --json");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains(message) && Catch::Contains("(on MPI rank 1 of 2)"));
  CHECK_THAT(r.out, Catch::Contains("\"error\"") && Catch::Contains("cannot open the file"));
  // What cannot be split says so.
  r = run_mrsc_launched(mpirun(2), "simulate " + model + " --precision 0.05 --stop paper");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("cannot be split between MPI processes"));
  r = run_mrsc_launched(mpirun(2), "analyze " + model);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("mrsc analyze does not share its work between MPI processes"));
}

TEST_CASE("mpirun -np 2 synth --evaluator mc runs the single process's synthesis, and a stop writes the best so far",
          "[cli][mpi][synth]") {
  Scratch scratch("mrsc-mpi-synth-test");
  const std::string one_out = scratch.path("one.yaml"), mpi_out = scratch.path("mpi.yaml");
  const std::string run = "synth " + example("aliasing/internal-state.yaml") +
                          " --robots 3 --method pact-nois-nocomm --evaluator mc --trials 2000 --generations 3 --threads 1 --json";
  const auto one = run_mrsc(run + " -o " + quote(one_out));
  const auto mpi = run_mrsc_launched(mpirun(2), run + " -o " + quote(mpi_out));
  INFO(mpi.err);
  REQUIRE(one.code == 0);
  REQUIRE(mpi.code == 0);
  auto timeless = [](const std::string& text, const std::string& out) {
    auto j = nlohmann::json::parse(text);
    j.erase("seconds");
    j.erase("evaluation_seconds");
    j.erase("output");
    std::string s = j.dump();
    for (std::size_t at = s.find(out); at != std::string::npos; at = s.find(out)) s.replace(at, out.size(), "OUTPUT");
    return s;
  };
  CHECK(nlohmann::json::parse(one.out)["evaluations"].get<int>() > 10);
  CHECK(timeless(mpi.out, mpi_out) == timeless(one.out, one_out));
  CHECK(slurp(one_out) == slurp(mpi_out));

  // Stopped by its time limit on every rank: every rank stops at the same evaluation, rank 0 writes.
  const std::string stopped = scratch.path("stopped.yaml");
  const auto s = run_mrsc_launched(mpirun(2), "synth " + example("aliasing/internal-state.yaml") +
                                                  " --robots 3 --method pact-nois-nocomm --evaluator mc --trials 3000 "
                                                  "--generations 100000 --time-limit 0.8 -o " + quote(stopped));
  CHECK(s.code == 3);
  CHECK_THAT(s.err, Catch::Contains("wrote the best controller so far"));
  CHECK(std::filesystem::exists(stopped));

  // The exact evaluator would do the same work on every rank: refused.
  const auto exact = run_mrsc_launched(mpirun(2), "synth " + example("aliasing/internal-state.yaml") + " --method dact-nois-nocomm");
  CHECK(exact.code == 2);
  CHECK_THAT(exact.err, Catch::Contains("give --evaluator mc"));
}

namespace {

// A failure's text with what differs from run to run left out: the seconds a chain build took, and
// the rank that reports it ("(on MPI rank 1 of 2)", main's addition under mpirun).
std::string comparable_error(std::string text) {
  const auto banner = text.find("\n-----");  // mpirun's own banner after the message
  if (banner != std::string::npos) text.erase(banner + 1);
  text = std::regex_replace(text, std::regex(" in [0-9.e+-]+ s\\."), " in T s.");
  return std::regex_replace(text, std::regex(" \\(on MPI rank [0-9]+ of [0-9]+\\)"), "");
}

}  // namespace

TEST_CASE("mpirun -np K sweep prints the single process's table, CSV, JSON and picture byte for byte", "[cli][mpi][sweep]") {
  Scratch scratch("mrsc-mpi-sweep-test");
  for (const std::string& run : {example("aliasing/internal-state.yaml") + " --param 'O(S0, <y>)=0.1:0.5:4' --robots 2,3",
                                 example("parametric/aliasing-noisy.yaml") + " --param alias=0.1:0.9:2 --robots 2,3 --bounds"}) {
    INFO(run);
    for (const char* form : {" --csv -", " --json", ""}) {
      INFO(form);
      const auto one = run_mrsc("sweep " + run + form);
      REQUIRE(one.code == 0);
      for (int ranks : {2, 3}) {  // 3 ranks: 10 or 6 jobs do not divide evenly
        if (ranks == 3 && std::string(form) != " --json") continue;  // the outputs come from one report: one form is enough
        const auto mpi = run_mrsc_launched(mpirun(ranks), "sweep " + run + form);
        INFO(ranks << " ranks: " << mpi.err);
        REQUIRE(mpi.code == 0);
        CHECK(mpi.out == one.out);
      }
    }
    const std::string one_svg = scratch.path("one.svg"), mpi_svg = scratch.path("mpi.svg");
    REQUIRE(run_mrsc("sweep " + run + " --svg " + quote(one_svg)).code == 0);
    REQUIRE(run_mrsc_launched(mpirun(2), "sweep " + run + " --svg " + quote(mpi_svg)).code == 0);
    const std::string svg = slurp(one_svg);
    CHECK(svg.size() > 1000);
    CHECK(svg == slurp(mpi_svg));
  }
}

TEST_CASE("under mpirun a sweep that fails at one point fails as one process does, at the same point", "[cli][mpi][sweep]") {
  const std::string model = example("aliasing/internal-state.yaml");
  // The grid leaves the probabilities' range from 1.25 on: job 3 (rank 1 of 2) fails first; rank 0
  // fails too, later, at 1.5. The message names 1.25, as in one process.
  // And --max-states 4 stops every chain of 3 robots (5 states): jobs 3, 4, 5 of 6, on both ranks.
  for (const std::string& run : {"sweep " + model + " --param 'O(S0, <y>)=0.5:1.5:4' --robots 2",
                                 "sweep " + model + " --param 'O(S0, <y>)=0.1:0.5:2' --robots 2,3 --max-states 4"}) {
    INFO(run);
    const auto one = run_mrsc(run);
    const auto one_json = run_mrsc(run + " --json");
    const auto mpi = run_mrsc_launched(mpirun(2), run);
    const auto mpi_json = run_mrsc_launched(mpirun(2), run + " --json");
    CHECK((one.code == 2 || one.code == 3));
    CHECK(mpi.code == one.code);
    CHECK(mpi_json.code == one.code);
    CHECK(mpi.out.empty());
    CHECK(comparable_error(mpi.err) == comparable_error(one.err));
    CHECK_THAT(mpi.err, Catch::Contains("(on MPI rank 1 of 2)"));
    CHECK(comparable_error(mpi_json.out) == comparable_error(one_json.out));
  }
  CHECK_THAT(run_mrsc(std::string("sweep ") + model + " --param 'O(S0, <y>)=0.5:1.5:4' --robots 2").err, Catch::Contains("sum to 1.25"));
}
