// `mrsc simulate --shard I/K` and `mrsc merge`: the parts of a run merged give the single run's output
// bit for bit for any K and thread counts, and merge refuses what is not one whole run (exit 2).
#include "DistributedHelpers.hpp"
#include "LongRunHelpers.hpp"
#include "support/RunMrsc.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

using mrsc::test::example;
using mrsc::test::quote;
using mrsc::test::run_mrsc;
using mrsc::test::Scratch;
using mrsc::test::slurp;
using mrsc::test::without_threads_json;
using mrsc::test::without_threads_line;

namespace {

// The part files of shards 0..k-1 of `run` (simulate arguments), shard i on threads[i % size] threads.
std::vector<std::string> shard_files(const Scratch& scratch, const std::string& run, int k, const std::vector<int>& threads,
                                     const std::string& tag) {
  std::vector<std::string> files;
  for (int i = 0; i < k; ++i) {
    const std::string file = scratch.path(tag + "-" + std::to_string(i) + ".json");
    const auto r = run_mrsc("simulate " + run + " --shard " + std::to_string(i) + "/" + std::to_string(k) + " --threads " +
                            std::to_string(threads[static_cast<std::size_t>(i) % threads.size()]) + " --out " + quote(file));
    INFO(r.err);
    REQUIRE(r.code == 0);
    REQUIRE(r.out.empty());  // --out: the part goes to the file
    files.push_back(file);
  }
  return files;
}

std::string joined(const std::vector<std::string>& files) {
  std::string s;
  for (auto it = files.rbegin(); it != files.rend(); ++it) s += " " + quote(*it);  // merge takes any order
  return s;
}

void spit(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("shards merged give the single run's output bit for bit, text and --json, for several K and thread counts",
          "[cli][shard]") {
  Scratch scratch("mrsc-shard-test");
  // Runs with successes, failures and timeouts (--max-rounds 3), and a Hoeffding precision run.
  for (const std::string& run : {example("aliasing/internal-state.yaml") + " --robots 3 --trials 20000 --seed 11 --max-rounds 3",
                                example("aliasing/stateless.yaml") + " --precision 0.02 --seed 5"}) {
    INFO(run);
    const auto text = run_mrsc("simulate " + run + " --threads 1");
    const auto json = run_mrsc("simulate " + run + " --threads 1 --json");
    REQUIRE(text.code == 0);
    REQUIRE(json.code == 0);
    for (int k : {1, 2, 3, 7}) {
      INFO("K = " << k);
      const auto files = shard_files(scratch, run, k, {1, 2, 3}, "k" + std::to_string(k));
      // A shard holds its own trials only: merging is what brings back the whole run.
      if (k > 1) {
        const auto part = nlohmann::json::parse(slurp(files[0]));
        CHECK(part["counts"]["trials"].get<std::uint64_t>() < nlohmann::json::parse(json.out)["trials"].get<std::uint64_t>());
      }
      const auto merged_text = run_mrsc("merge" + joined(files));
      const auto merged_json = run_mrsc("merge" + joined(files) + " --json");
      INFO(merged_text.err);
      REQUIRE(merged_text.code == 0);
      REQUIRE(merged_json.code == 0);
      CHECK(without_threads_line(merged_text.out) == without_threads_line(text.out));
      CHECK(without_threads_json(merged_json.out) == without_threads_json(json.out));
    }
    // Shards on one thread each, K of them: the merged output equals the K-thread run's in every byte.
    const auto files = shard_files(scratch, run, 2, {1}, "bytes");
    CHECK(run_mrsc("merge" + joined(files)).out == run_mrsc("simulate " + run + " --threads 2").out);
    CHECK(run_mrsc("merge" + joined(files) + " --json").out == run_mrsc("simulate " + run + " --threads 2 --json").out);
  }
}

TEST_CASE("merge refuses parts of different runs, duplicates, missing shards and damaged files, exit 2 naming the file",
          "[cli][shard]") {
  Scratch scratch("mrsc-merge-test");
  const std::string model = example("aliasing/internal-state.yaml");
  const std::string run = model + " --robots 3 --trials 3000 --seed 2";
  const auto files = shard_files(scratch, run, 3, {1}, "a");
  REQUIRE(run_mrsc("merge" + joined(files)).code == 0);

  auto refused = [&](const std::string& parts, const std::string& message) {
    const auto r = run_mrsc("merge " + parts);
    INFO(parts);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(message));
    return r;
  };
  refused(quote(files[0]) + " " + quote(files[2]), "missing shard 1/3");
  refused(quote(files[0]) + " " + quote(files[1]) + " " + quote(files[1]) + " " + quote(files[2]), "is given twice");

  // One shard of another run each: seed, robots, trials, shard count, model.
  struct Other {
    std::string run, what;
  };
  for (const Other& o : {Other{model + " --robots 3 --trials 3000 --seed 3", "has seed 3"},
                         Other{model + " --robots 4 --trials 3000 --seed 2", "has robots 4"},
                         Other{model + " --robots 3 --trials 3001 --seed 2", "planned trials 3001"},
                         Other{model + " --robots 3 --trials 3000 --seed 2 --max-rounds 7", "has max rounds 7"},
                         Other{example("aliasing/stateless.yaml") + " --robots 3 --trials 3000 --seed 2", "model digest"}}) {
    const std::string other = scratch.path("other.json");
    REQUIRE(run_mrsc("simulate " + o.run + " --shard 1/3 --out " + quote(other)).code == 0);
    const auto r = refused(quote(files[0]) + " " + quote(other) + " " + quote(files[2]), o.what);
    CHECK_THAT(r.err, Catch::Contains("other.json") && Catch::Contains("different runs"));
  }
  const std::string four = scratch.path("four.json");
  REQUIRE(run_mrsc("simulate " + run + " --shard 1/4 --out " + quote(four)).code == 0);
  refused(quote(files[0]) + " " + quote(four), "has shard count 4");

  // Damaged parts: not JSON, another JSON, counts edited so that they no longer add up.
  const std::string bad = scratch.path("bad.json");
  spit(bad, "{ not json");
  refused(quote(bad), "bad.json: not JSON");
  spit(bad, "{\"format\": \"something else\"}");
  refused(quote(bad), "bad.json: not a part file");
  auto part = nlohmann::ordered_json::parse(slurp(files[1]));
  part["counts"]["successes"] = part["counts"]["successes"].get<std::uint64_t>() + 1;
  spit(bad, part.dump());
  refused(quote(files[0]) + " " + quote(bad) + " " + quote(files[2]), "do not add up");
  part = nlohmann::ordered_json::parse(slurp(files[1]));
  part["shard"]["first"] = 0;
  spit(bad, part.dump());
  refused(quote(files[0]) + " " + quote(bad) + " " + quote(files[2]), "does not cover the trials");
  refused(quote(scratch.path("no-such-part.json")), "no-such-part.json");
}

TEST_CASE("the options --shard and --out are checked before the trials, and the paper rule cannot be sharded", "[cli][shard]") {
  Scratch scratch("mrsc-shard-args-test");
  const std::string model = example("aliasing/internal-state.yaml");
  for (const char* shard : {"3", "3/3", "-1/3", "0/0", "a/b", "1/2/3", "0.5/2"}) {
    INFO(shard);
    const auto r = run_mrsc("simulate " + model + " --shard " + quote(shard));
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--shard must be I/K"));
  }
  auto r = run_mrsc("simulate " + model + " --out " + quote(scratch.path("x.json")));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--out needs --shard"));
  r = run_mrsc("simulate " + model + " --precision 0.05 --stop paper --shard 0/2");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("cannot be split into shards"));
  r = run_mrsc("simulate " + model + " --trials 1e12 --shard 0/2 --out " + quote(scratch.path("no/such/dir/x.json")));
  CHECK(r.code == 2);  // at once, not after 10^12 trials
}

TEST_CASE("a shard stopped by its time limit writes its part marked as such, and merge refuses it", "[cli][shard][stop]") {
  Scratch scratch("mrsc-shard-stop-test");
  const std::string run = example("aliasing/internal-state.yaml") + " --trials 1e11 --seed 1";
  const std::string p0 = scratch.path("p0.json"), p1 = scratch.path("p1.json");
  auto r = run_mrsc("simulate " + run + " --shard 0/2 --time-limit 0.3 --out " + quote(p0));
  CHECK(r.code == 3);
  const auto part = nlohmann::json::parse(slurp(p0));
  CHECK(part["interrupted"] == true);
  CHECK(part["counts"]["trials"].get<std::uint64_t>() < 50'000'000'000ULL);
  REQUIRE(run_mrsc("simulate " + run + " --shard 1/2 --time-limit 0.3 --out " + quote(p1)).code == 3);
  r = run_mrsc("merge " + quote(p0) + " " + quote(p1));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("p0.json: shard 0/2 is incomplete") && Catch::Contains("run that shard again"));
}
