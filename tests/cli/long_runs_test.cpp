// Issue 12 end to end: what a user sees of the defects fixed (the exit codes 2, 3 and 130, never 4),
// of --time-limit and Ctrl-C on long runs, of --json errors, and of the one rule for integer options.
#include "support/LargeModels.hpp"
#include "LongRunHelpers.hpp"
#include "support/RunMrsc.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

using mrsc::test::example;
using mrsc::test::quote;
using mrsc::test::run_mrsc;
using mrsc::test::Scratch;
using mrsc::test::seconds_since;
using mrsc::test::run_mrsc_interrupted;
using mrsc::test::run_mrsc_interrupted_burst;
using mrsc::test::run_mrsc_launched;
using mrsc::test::run_mrsc_signalled_until_exit;
using mrsc::test::run_mrsc_limited;

namespace {

namespace fs = std::filesystem;

// A scratch directory for the files a test writes, removed with it.


// One robot observes <x> with probability 1e-400 and then succeeds: P(success) = 1 exactly, but a
// double holds 1e-400 as 0.
const char* kTiny = "format: mrsc/1\nrobots: 1\nworld:\n  states:\n    S0:\n      observe: {\"<x>\": 1e-400, \"<y>\": 0.5}\n"
                    "      act:\n        \"<a>\": {S1: 1}\ntask:\n  start: S0\n  terminal: [S1]\n  edges: [[S0, S1]]\n"
                    "controller:\n  act:\n    - \"Act(<x>, *, {}, <a>) = 1\"\n";

const std::string kHuge = mrsc::test::huge_model();

}  // namespace

TEST_CASE("a name that is not UTF-8 is invalid input with --json too: exit 2 and a JSON error, never 4 (defect 2)", "[cli][json]") {
  Scratch s("mrsc-long-runs");
  const std::string bad = s.file("bad.yaml", "format: mrsc/1\nname: \"caf\xe9\"\n");
  for (const char* cmd : {"check --json", "analyze --json", "simulate --json"}) {
    INFO(cmd);
    auto r = run_mrsc(std::string(cmd) + " " + quote(bad));
    CHECK(r.code == 2);
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["error"]["code"] == 2);
    CHECK(j["error"]["file"] == bad);
    CHECK(j["error"]["line"] == 2);
    CHECK(j["error"]["column"] == 11);
    CHECK_THAT(j["error"]["message"].get<std::string>(), Catch::StartsWith("the file is not valid UTF-8"));
    CHECK_THAT(r.err, Catch::Contains("bad.yaml:2:11: error: the file is not valid UTF-8"));
  }
}

TEST_CASE("with --json every error becomes into one JSON object on stdout, with its exit code", "[cli][json]") {
  auto usage = run_mrsc("analyze --json --no-such-option " + example("aliasing/stateless.yaml"));
  CHECK(usage.code == 2);
  CHECK(nlohmann::json::parse(usage.out)["error"]["code"] == 2);
  auto guard = run_mrsc("analyze --json " + example("aliasing/internal-state.yaml") + " --robots 20 --max-states 5");
  CHECK(guard.code == 3);
  auto j = nlohmann::json::parse(guard.out);
  CHECK(j["error"]["code"] == 3);
  CHECK(j["error"]["file"].is_null());
  CHECK_THAT(j["error"]["message"].get<std::string>(), Catch::StartsWith("the chain has more than --max-states 5 states"));
}

TEST_CASE("simulate --threads 1024 is clamped, and under a memory limit it runs instead of exiting 4 (defect 2)", "[cli][threads]") {
  auto r = run_mrsc("simulate --json --trials 1000 --threads 1024 " + example("aliasing/internal-state.yaml"));
  REQUIRE(r.code == 0);
  CHECK(nlohmann::json::parse(r.out)["threads"].get<int>() <= 4 * static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  CHECK_THAT(r.err, Catch::Contains("--threads 1024 lowered to"));
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of address space for its shadow memory: no ulimit -v here.
  WARN("skipped under AddressSanitizer: a virtual-memory limit stops any sanitized program");
#else
  auto limited = run_mrsc_limited("simulate --trials 1000 --threads 1024 " + example("aliasing/internal-state.yaml"), 400000);
  CHECK((limited.code == 0 || limited.code == 3));  // 1024 thread stacks did not fit: std::system_error, exit 4
  if (limited.code == 3) CHECK_THAT(limited.err, Catch::StartsWith("error: "));
#endif
}

TEST_CASE("check on sums within the tolerance and on 1e-400 never reports an internal error (defect 3)", "[cli][exact]") {
  Scratch s("mrsc-long-runs");
  const std::string stuck = "format: mrsc/1\nrobots: 2\nworld:\n  states:\n    S0:\n      observe: {\"<x>\": 1}\n      act:\n        \"<a>\": ";
  const std::string rest = "\n    S1:\n      observe: {\"<z>\": 1}\n      act:\n        \"<b>\": {S2: 1}\ntask:\n  start: S0\n  terminal: [S2]\n"
                           "  edges: [[S0, S1], [S1, S2]]\ncontroller:\n  act:\n    - \"Act(<x>, *, {}, <a>) = 1\"\n";
  for (const char* outcomes : {"{S1: 0.5, stay: 0.4999999999}", "{S1: 1e-400, stay: 1}"}) {
    INFO(outcomes);
    auto r = run_mrsc("check " + quote(s.file("m.yaml", stuck + outcomes + rest)));
    CHECK(r.code == 1);  // the dead end in S1 is an error-level finding; the run itself completes
    CHECK(r.out.find("internal check failed") == std::string::npos);
    CHECK(r.err.find("internal") == std::string::npos);
    CHECK_THAT(r.out, Catch::Contains("not-confirmed-exactly"));
  }
}

TEST_CASE("a probability of 1e-400 is reported by analyze, crosscheck and simulate, never silently 0 (defect 4)", "[cli][underflow]") {
  Scratch s("mrsc-long-runs");
  const std::string tiny = quote(s.file("tiny.yaml", kTiny));
  auto a = run_mrsc("analyze --json " + tiny);
  REQUIRE(a.code == 0);
  auto j = nlohmann::json::parse(a.out);
  CHECK(j["underflow"] == true);  // was false, with P(success) 0 for a true 1
  CHECK_THAT(j["underflow_source"].get<std::string>(), Catch::Contains("tiny.yaml:6:17: O(S0, <x>) = 1e-400"));
  CHECK_THAT(a.err, Catch::Contains("tiny.yaml:6:17") && Catch::Contains("--solver rational"));
  auto exact = nlohmann::json::parse(run_mrsc("analyze --json --solver rational " + tiny).out);
  CHECK(exact["p_success_exact"] == "1");
  CHECK(exact["underflow"] == false);

  auto c = run_mrsc("crosscheck --trials 200 " + tiny);
  CHECK_THAT(c.out, Catch::Contains("agree (but see the underflow warning on stderr)"));
  CHECK_THAT(c.err, Catch::Contains("tiny.yaml:6:17") && Catch::Contains("--solver rational"));
  auto cj = nlohmann::json::parse(run_mrsc("crosscheck --json --trials 200 " + tiny).out);
  CHECK(cj["underflow"] == true);

  auto m = run_mrsc("simulate --json --trials 100 " + tiny);
  REQUIRE(m.code == 0);
  CHECK(nlohmann::json::parse(m.out)["underflow"] == true);
  CHECK_THAT(m.err, Catch::Contains("tiny.yaml:6:17"));
}

TEST_CASE("a probability of 1e-400 is reported by query and by export without --exact, never silently 0 (issue 12, item 4)", "[cli][underflow]") {
  Scratch s("mrsc-long-runs");
  const std::string tiny = quote(s.file("tiny.yaml", kTiny));
  auto q = run_mrsc("query " + tiny + " 'P>=1 [ F success ]'");
  CHECK(q.code == 1);  // the double verdict stays false (P = 0 in doubles), but it is no longer silent
  CHECK_THAT(q.err, Catch::Contains("tiny.yaml:6:17: O(S0, <x>) = 1e-400") && Catch::Contains("--solver rational"));
  auto qj = run_mrsc("query --json " + tiny + " 'P>=1 [ F success ]'");
  auto j = nlohmann::json::parse(qj.out);
  CHECK(j["underflow"] == true);
  CHECK_THAT(j["underflow_source"].get<std::string>(), Catch::Contains("tiny.yaml:6:17: O(S0, <x>) = 1e-400"));
  auto qr = run_mrsc("query --json --solver rational " + tiny + " 'P>=1 [ F success ]'");
  CHECK(qr.code == 0);
  auto jr = nlohmann::json::parse(qr.out);
  CHECK(jr["underflow"] == false);
  CHECK(jr["properties"][0]["verdict"] == true);
  CHECK(qr.err.empty());

  const std::string prefix = quote(s.path("t"));
  auto e = run_mrsc("export " + tiny + " --prism " + prefix);
  CHECK(e.code == 0);
  CHECK_THAT(e.err, Catch::Contains("tiny.yaml:6:17: O(S0, <x>) = 1e-400") && Catch::Contains("--exact"));
  auto ej = nlohmann::json::parse(run_mrsc("export --json " + tiny + " --prism " + prefix).out);
  CHECK(ej["underflow"] == true);
  CHECK_THAT(ej["underflow_source"].get<std::string>(), Catch::Contains("tiny.yaml:6:17"));
  auto x = run_mrsc("export --json --exact " + tiny + " --prism " + prefix);
  CHECK(x.code == 0);
  CHECK(x.err.empty());
  CHECK(nlohmann::json::parse(x.out)["underflow"] == false);
  std::ifstream tra(s.path("t.tra"));
  std::string text((std::istreambuf_iterator<char>(tra)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Catch::Contains("\n0 1 1/1" + std::string(400, '0') + "\n"));  // --exact keeps the fraction
}

TEST_CASE("the input limit is overridden by --max-input-bytes, the input limit, for model and layout files alike (defect 6)", "[cli][input]") {
  auto r = run_mrsc("check --max-input-bytes 100 " + example("aliasing/stateless.yaml"));
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("error: the file is larger than the input limit of 100 bytes (--max-input-bytes raises it)"));
  CHECK(run_mrsc("check --max-input-bytes 1e6 " + example("aliasing/stateless.yaml")).code == 0);
  CHECK(run_mrsc("construction --max-input-bytes 10 " + example("construction/task1.yaml")).code == 2);
}

TEST_CASE("a write that fails is exit 3 with the reason, and nothing half-written stays (defect 7)", "[cli][output]") {
  auto synth = run_mrsc("synth " + example("aliasing/stateless.yaml") + " --method dact-nois-nocomm -o /dev/full");
  CHECK(synth.code == 3);  // was "Wrote /dev/full" and 0
  CHECK_THAT(synth.err, Catch::Contains("cannot write /dev/full: No space left on device"));
  CHECK(synth.out.find("Wrote") == std::string::npos);
  CHECK(run_mrsc("construction " + example("construction/task1.yaml") + " -o /dev/full").code == 3);
  CHECK(run_mrsc("color " + example("aliasing/communication.yaml") + " --dot /dev/full").code == 3);
  CHECK(run_mrsc("export " + example("aliasing/stateless.yaml") + " --dot /dev/full").code == 3);
  auto nodir = run_mrsc("export " + example("aliasing/stateless.yaml") + " --prism /nonexistent-dir/x");
  CHECK(nodir.code == 2);
  CHECK_THAT(nodir.err, Catch::Contains("/nonexistent-dir/x.tra"));
  Scratch s("mrsc-long-runs");
  CHECK(run_mrsc("synth " + example("aliasing/stateless.yaml") + " --method dact-nois-nocomm -o " + quote((s.dir / "c.yaml").string())).code == 0);
  CHECK(s.entries() == 1);  // the file, no temporary beside it
}

TEST_CASE("a time limit during a chain build that polls stops it cooperatively, saying how far it got", "[cli][time-limit]") {
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_mrsc("analyze " + example("tracker/tracker8.yaml") + " --robots 16 --no-lumping --time-limit 1.5 --progress");
  CHECK(seconds_since(t0) < 6.0);
  CHECK(r.code == 3);
  CHECK_THAT(r.err, Catch::Contains("mrsc analyze: building the chain: ") && Catch::Contains(" states explored, "));
  CHECK_THAT(r.err, Catch::Contains("done so far: building the chain: "));
  CHECK(r.err.find("ended without one") == std::string::npos);  // not the supervisor's hard stop
}

TEST_CASE("simulate and crosscheck stopped by --time-limit print the estimate so far, marked, and exit 3", "[cli][time-limit]") {
  auto r = run_mrsc("simulate --json --trials 1e9 --time-limit 1 " + example("aliasing/internal-state.yaml"));
  CHECK(r.code == 3);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["interrupted"] == true);
  CHECK(j["trials"].get<long long>() > 0);
  CHECK(j["trials"].get<long long>() < 1000000000LL);
  CHECK(j["successes"].get<long long>() + j["failures"].get<long long>() + j["timeouts"].get<long long>() == j["trials"].get<long long>());
  auto c = run_mrsc("crosscheck --trials 1e9 --time-limit 1 " + example("aliasing/internal-state.yaml"));
  CHECK(c.code == 3);
  CHECK_THAT(c.out, Catch::Contains("INTERRUPTED after "));
}

TEST_CASE("Ctrl-C stops simulate at the next trials with the estimate so far, exit 130; twice stops at once", "[cli][interrupt]") {
  auto r = run_mrsc_interrupted("simulate --json --trials 1e9 " + example("aliasing/internal-state.yaml"), 1.0);
  CHECK(r.code == 130);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["interrupted"] == true);
  CHECK_THAT(j["stopped_by"].get<std::string>(), Catch::StartsWith("interrupted while simulating"));
  CHECK(j["stop"]["interrupted"] == true);
  CHECK(j["stop"]["guarantee"] == false);  // before: true, though the run stopped where no rule chose
  // The chain build polls inside its one huge round, so a first signal stops it cooperatively.
  auto huge = run_mrsc_interrupted("analyze " + kHuge, 1.0);
  CHECK(huge.code == 130);
  CHECK_THAT(huge.err, Catch::Contains("interrupted while building the chain (inside one round)"));
}

TEST_CASE("one stop request delivered twice at once (GNU timeout signals the child, then its group) still gives the estimate", "[cli][interrupt]") {
  // Before: 2 runs of 6 printed "interrupted twice" and no estimate. Both signals come from the
  // shell within a few milliseconds, as timeout's two do.
  auto r = run_mrsc_interrupted_burst("simulate --json --trials 1e12 " + example("aliasing/internal-state.yaml"), 1.0, 2);
  CHECK(r.code == 130);
  INFO(r.err);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["interrupted"] == true);
  CHECK(j["trials"].get<long long>() > 0);
  auto t = run_mrsc_launched("timeout --preserve-status -s INT 1", "simulate --json --trials 1e12 " + example("aliasing/internal-state.yaml"));
  CHECK(t.code == 130);
  CHECK(nlohmann::json::parse(t.out)["interrupted"] == true);
}

TEST_CASE("a second Ctrl-C stops at once a run that cannot stop where it is: waiting to open a FIFO no one writes", "[cli][interrupt]") {
  // The main thread is blocked in open(2), where no stop condition is polled: the first signal can
  // only be noted, the second ends the process from the supervisor thread (cli/RunControl.cpp). A
  // signal every 0.3 s until it ends: one that comes before mrsc's handler is installed is lost.
  Scratch s("mrsc-twice");
  const std::string fifo = (s.dir / "model.yaml").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  auto r = run_mrsc_signalled_until_exit("analyze --json " + quote(fifo), 0.5, 0.3);
  CHECK(r.code == 130);
  CHECK_THAT(r.err, Catch::Contains("error: interrupted twice: stopped at once, without results"));
  auto j = nlohmann::json::parse(r.out);  // --json: the error as one object on stdout, as for every error
  CHECK(j["error"]["code"] == 130);
}

TEST_CASE("synth stopped by Ctrl-C or --time-limit writes the best controller so far to -o, whole", "[cli][interrupt]") {
  Scratch s("mrsc-long-runs");
  const std::string out = (s.dir / "best.yaml").string();
  const std::string args = "synth " + example("construction/task1-world.yaml") +
                           " --method pact-nois-nocomm --optimizer gradient --starts 2000 -o " + quote(out);
  auto r = run_mrsc(args + " --time-limit 2");
  CHECK(r.code == 3);
  CHECK_THAT(r.err, Catch::Contains("wrote the best controller so far to"));
  REQUIRE(fs::exists(out));
  CHECK(run_mrsc("check " + quote(out)).code == 0);
  std::ifstream in(out);
  std::string first;
  std::getline(in, first);
  CHECK_THAT(first, Catch::Contains("was STOPPED before it ended: this is the best of the"));
  CHECK(s.entries() == 1);
  fs::remove(out);
  auto i = run_mrsc_interrupted(args, 1.5);
  CHECK(i.code == 130);
  CHECK(fs::exists(out));
  CHECK(s.entries() == 1);
}

TEST_CASE("integer options follow one rule: digits with an optional exponent, and the text in the message (defect 9)", "[cli][integers]") {
  const std::string m = example("aliasing/internal-state.yaml");
  CHECK(run_mrsc("analyze " + m + " --robots 1e1").code == 0);  // was refused while --trials 1e3 was accepted
  CHECK(run_mrsc("simulate " + m + " --robots 1e1 --trials 1e3").code == 0);
  CHECK(run_mrsc("check " + m + " --max-states 1e6").code == 0);
  CHECK(run_mrsc("synth " + m + " --method dact-is-nocomm --max-candidates 1e1").code <= 1);
  auto big = run_mrsc("analyze " + m + " --robots 99999999999999999999");
  CHECK(big.code == 2);
  CHECK_THAT(big.err, Catch::Contains("--robots must be an integer between 1 and 1000000, got '99999999999999999999'"));
  for (const char* bad : {"2.5", "-3", "1e", "ten"}) {
    auto r = run_mrsc("analyze " + m + " --robots " + bad);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(std::string("got '") + bad + "'"));
  }
}

TEST_CASE("export --json says what it wrote and how big", "[cli][export]") {
  Scratch s("mrsc-long-runs");
  const std::string prefix = (s.dir / "chain").string();
  auto r = run_mrsc("export --json " + example("aliasing/stateless.yaml") + " --prism " + quote(prefix));
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["files"].size() == 3);
  for (const auto& f : j["files"]) CHECK(f["bytes"].get<std::uintmax_t>() == fs::file_size(f["path"].get<std::string>()));
  CHECK(j["files"][0]["path"] == prefix + ".tra");
  CHECK(j["states"].get<int>() > 0);
}

TEST_CASE("the help of every command lists the exit codes", "[cli][help]") {
  for (const char* cmd : {"check", "simulate", "analyze", "crosscheck", "export", "color", "synth", "construction", "query", "curves"}) {
    INFO(cmd);
    auto r = run_mrsc(std::string(cmd) + " --help");
    CHECK(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("Exit codes: 0 success; 1 a finding") && Catch::Contains("130 interrupted"));
  }
}
