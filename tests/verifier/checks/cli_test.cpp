// `mrsc check` and `mrsc color` as a user runs them: exit codes (0, 1 on an error finding, 2 on invalid
// input), --json that parses and keeps the foundation fields, the paper notation, --dot.
#include "support/LargeModels.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Run {
  int code = -1;
  std::string out;
};

Run cli(const std::string& args) {
  std::string cmd = std::string(MRSC_BINARY) + " " + args + " 2>/dev/null";
  Run r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string example(const std::string& rel) { return std::string(MRSC_SOURCE_DIR) + "/examples/" + rel; }

std::vector<nlohmann::json> findings(const nlohmann::json& j, const std::string& code) {
  std::vector<nlohmann::json> out;
  for (const auto& f : j["findings"])
    if (f["code"] == code) out.push_back(f);
  return out;
}

}  // namespace

TEST_CASE("mrsc check --json names the troublesome aliasing of the stateless example and exits 0", "[cli][check]") {
  Run r = cli("check --json " + example("aliasing/stateless.yaml"));
  CHECK(r.code == 0);
  nlohmann::json j = nlohmann::json::parse(r.out);
  // The foundation summary fields are still there.
  for (const char* k : {"model", "name", "robots", "states", "terminal_states", "edges", "observations", "actions", "rules", "class",
                        "declared_class", "warnings"})
    CHECK(j.contains(k));
  CHECK(j["class"] == "DAct-NoIS-NoComm");
  auto t = findings(j, "troublesome-aliasing");
  REQUIRE(t.size() == 1);
  CHECK(t[0]["severity"] == "warning");
  CHECK(t[0]["states"] == nlohmann::json::array({"S0"}));
  CHECK(t[0]["related_states"] == nlohmann::json::array({"S1"}));
  CHECK(t[0]["observations"] == nlohmann::json::array({"<x>"}));
  CHECK(t[0]["actions"] == nlohmann::json::array({"<b>"}));
  CHECK(t[0]["rules"] == nlohmann::json::array({"Act(<x>, *, {}, <b>) = 1"}));
  CHECK(j["finding_counts"]["error"] == 0);
  CHECK(j["observability"]["closest"]["distance_exact"] == "0.5");
}

TEST_CASE("mrsc check exits 1 for the stuck communication controller with one robot and prints the witness", "[cli][check]") {
  Run r = cli("check --robots 1 --json " + example("aliasing/communication.yaml"));
  CHECK(r.code == 1);
  nlohmann::json j = nlohmann::json::parse(r.out);
  auto s = findings(j, "stuck-class");
  REQUIRE(s.size() == 1);
  CHECK(s[0]["severity"] == "error");
  REQUIRE(s[0]["witness"].size() == 2);
  CHECK(s[0]["witness"][0]["state"] == "(S0, m0:1)");
  CHECK(s[0]["witness"][1]["state"] == "(S1, m0:1)");
  Run text = cli("check --robots 1 " + example("aliasing/communication.yaml"));
  CHECK(text.code == 1);
  CHECK(text.out.find("error [stuck-class]") != std::string::npos);
  CHECK(text.out.find("round 1  (S1, m0:1)") != std::string::npos);
  // With two robots the message guard holds: exit 0, the guard named.
  Run two = cli("check " + example("aliasing/communication.yaml"));
  CHECK(two.code == 0);
  CHECK(two.out.find("Guarded by message c0") != std::string::npos);
}

TEST_CASE("mrsc check groups findings by severity and exits 2 on invalid input", "[cli][check]") {
  Run r = cli("check " + example("checks/missing-rule.yaml"));
  CHECK(r.code == 1);
  auto e = r.out.find("  error ["), w = r.out.find("  warning ["), n = r.out.find("  note [");
  REQUIRE(e != std::string::npos);
  REQUIRE(w != std::string::npos);
  REQUIRE(n != std::string::npos);
  CHECK(e < w);
  CHECK(w < n);
  CHECK(cli("check /nonexistent/model.yaml").code == 2);
  CHECK(cli("check --robots 0 " + example("aliasing/stateless.yaml")).code == 2);
  CHECK(cli("check --max-states 0 " + example("aliasing/stateless.yaml")).code == 2);
  // A model without a controller gets the observability checks only.
  Run world = cli("check --json " + example("checks/unobservable.yaml"));
  CHECK(world.code == 0);
  nlohmann::json j = nlohmann::json::parse(world.out);
  CHECK(j["controller_checks"].is_null());
  CHECK(findings(j, "unobservable-state").size() == 1);
}

TEST_CASE("mrsc check --no-chain and a tiny --max-states skip the chain-based checks but keep the static ones", "[cli][check]") {
  Run r = cli("check --json --max-states 1 " + example("checks/missing-rule.yaml"));
  CHECK(r.code == 1);  // the static dead end is still an error
  nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(findings(j, "chain-skipped").size() == 1);
  CHECK(findings(j, "stuck-class").empty());
  CHECK(j["controller_checks"]["chain"]["built"] == false);
  Run n = cli("check --json --no-chain " + example("checks/leaky-guard.yaml"));
  CHECK(n.code == 0);
  CHECK(findings(nlohmann::json::parse(n.out), "troublesome-aliasing").size() == 1);
}

TEST_CASE("mrsc color reports greedy 4 and a proved optimum of 3 messages in the paper's notation", "[cli][color]") {
  const std::string dot = (std::filesystem::temp_directory_path() / ("mrsc-color-test-" + std::to_string(getpid()) + ".dot")).string();
  Run r = cli("color --json --dot " + dot + " " + example("checks/interference.yaml"));
  CHECK(r.code == 0);
  nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["greedy"]["messages"] == 4);
  CHECK(j["exact"]["messages"] == 3);
  CHECK(j["exact"]["proved_optimal"] == true);
  CHECK(j["action_rules"] == "baseline");
  CHECK(j["vertices"].size() == 6);
  CHECK(j["edges"].size() == 10);
  REQUIRE(j["comm"].size() == 6);
  CHECK(j["comm"][0] == "Comm(<u0>, c0) = 1");
  std::ifstream f(dot);
  std::stringstream text;
  text << f.rdbuf();
  CHECK(text.str().find("graph interference {") != std::string::npos);
  CHECK(text.str().find("v0 -- v2") != std::string::npos);
  std::remove(dot.c_str());

  Run plain = cli("color " + example("aliasing/stateless.yaml"));
  CHECK(plain.code == 0);
  CHECK(plain.out.find("Comm(<z>, c0) = 1") != std::string::npos);
  CHECK(plain.out.find("Act(<x>, *, {c0}, <b>) = 1") != std::string::npos);
  CHECK(cli("color --time-limit -1 " + example("aliasing/stateless.yaml")).code == 2);
  CHECK(cli("color /nonexistent/model.yaml").code == 2);
}

TEST_CASE("mrsc color --all colours every observation of every X_m", "[cli][color]") {
  Run one = cli("color --json " + example("construction/task1-world.yaml"));
  Run all = cli("color --json --all " + example("construction/task1-world.yaml"));
  REQUIRE(one.code == 0);
  REQUIRE(all.code == 0);
  nlohmann::json a = nlohmann::json::parse(all.out), o = nlohmann::json::parse(one.out);
  std::size_t xm = 0;
  for (const auto& s : a["states"]) xm += s["X_m"].size();
  CHECK(a["vertices"].size() == xm);
  CHECK(o["vertices"].size() <= a["vertices"].size());
  // Observations of one state occur together there (case 1): they all need different messages.
  CHECK(a["exact"]["messages"] == 4);
}

TEST_CASE("mrsc check on 4000 alike states is fast and small, with grouped findings and a capped report (issue 12, defect 5)", "[cli][check][scale]") {
  const auto path = std::filesystem::temp_directory_path() / ("mrsc-alike-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << mrsc::test::linear_task_yaml(4000);
  Run r = cli("check --json " + path.string());
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  CHECK(usage.ru_maxrss < 1024 * 1024);  // KiB (about 60 MB, 320 MB under AddressSanitizer): the pairs took 7.9 GB
  REQUIRE(r.code == 0);
  nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(findings(j, "unobservable-state").size() == 1);
  CHECK(findings(j, "unobservable-state")[0]["states"].size() == 4000);
  CHECK(j["findings"].size() == 3);
  Run text = cli("check " + path.string());
  CHECK(text.out.find("... and 3980 more states (--json lists them all)") != std::string::npos);
  CHECK(text.out.size() < 10000);
  std::filesystem::remove(path);
}
