// Writing and reading the part files of `mrsc simulate --shard` (cli/SimulationPart.hpp). Every
// count is an integer in the file (the 128-bit round sums as decimal text), so nothing is rounded.
#include "SimulationPart.hpp"

#include "Output.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"
#include "mrsc/parse/ModelWriter.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace mrsc::cli {
namespace {

using json = nlohmann::ordered_json;

std::string u128_text(mc::u128 x) {
  if (x == 0) return "0";
  std::string s;
  while (x) {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(x % 10)));
    x /= 10;
  }
  return s;
}

// Throws std::invalid_argument for anything but decimal digits that fit.
mc::u128 parse_u128(const std::string& s) {
  if (s.empty() || s.size() > 39) throw std::invalid_argument("not a count");
  mc::u128 x = 0;
  for (char c : s) {
    if (c < '0' || c > '9') throw std::invalid_argument("not a count");
    const mc::u128 next = x * 10 + static_cast<unsigned>(c - '0');
    if (next / 10 != x) throw std::invalid_argument("count too large");
    x = next;
  }
  return x;
}

json counts_json(const mc::TrialCounts& c) {
  return {{"trials", c.trials},
          {"successes", c.successes},
          {"failures", c.failures},
          {"timeouts", c.timeouts},
          {"stuck", c.stuck},
          {"ended", c.ended},
          {"rounds_sum", u128_text(c.rounds_sum)},
          {"rounds_squares", u128_text(c.rounds_squares)},
          {"rounds_simulated", c.rounds_simulated},
          {"reached", c.reached},
          {"ended_in", c.ended_in}};
}

}  // namespace

std::string model_digest(const Model& model) {
  const std::string text = write_model_yaml(model);
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a: a check that parts come from one model, not a secret
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string part_text(const SimulationPart& p) {
  json warnings = json::array();
  for (const auto& [location, message] : p.model.warnings) warnings.push_back({{"location", location}, {"message", message}});
  json model = {{"path", p.model.path},
                {"name", p.model.name},
                {"digest", p.digest},
                {"states", p.model.states},
                {"terminal", p.model.terminal},
                {"warnings", warnings},
                {"tiny_probability", p.model.tiny_probability ? json(*p.model.tiny_probability) : json(nullptr)}};
  json stop = {{"rule", std::string(mc::stop_rule_name(p.options.stop))}};
  if (p.options.stop != mc::StopRule::Trials) stop["precision"] = p.options.precision;
  json j = {{"format", kPartFormat},
            {"model", model},
            {"robots", p.robots},
            {"seed", p.options.seed},
            {"max_rounds", p.options.max_rounds},
            {"stop", stop},
            {"confidence", p.options.confidence},
            {"interval", std::string(mc::method_name(p.options.interval))},
            {"planned_trials", p.planned},
            {"shard", {{"index", p.shard.index}, {"count", p.shard.count}, {"first", p.range.first}, {"last", p.range.last}}},
            {"counts", counts_json(p.counts)},
            {"threads", p.threads},
            {"interrupted", p.interrupted},
            {"stopped_by", p.interrupted ? json(p.stopped_by) : json(nullptr)}};
  return json_text(j) + "\n";
}

SimulationPart read_part(const std::string& path, std::uint64_t max_bytes) {
  const std::string text = read_input_file(path, max_bytes);
  auto bad = [&](const std::string& what) -> InputError {
    return InputError(path + ": " + what + " (expected a part file written by `mrsc simulate --shard I/K`, format " +
                      kPartFormat + ")");
  };
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception&) {
    throw bad("not JSON");
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != kPartFormat) throw bad("not a part file");
  SimulationPart p;
  try {
    const json& m = j.at("model");
    p.model.path = m.at("path").get<std::string>();
    p.model.name = m.at("name").get<std::string>();
    p.digest = m.at("digest").get<std::string>();
    p.model.states = m.at("states").get<std::vector<std::string>>();
    p.model.terminal = m.at("terminal").get<std::vector<bool>>();
    for (const json& w : m.at("warnings")) p.model.warnings.emplace_back(w.at("location").get<std::string>(), w.at("message").get<std::string>());
    if (!m.at("tiny_probability").is_null()) p.model.tiny_probability = m["tiny_probability"].get<std::string>();
    p.robots = j.at("robots").get<int>();
    p.options.seed = j.at("seed").get<std::uint64_t>();
    p.options.max_rounds = j.at("max_rounds").get<int>();
    const std::string rule = j.at("stop").at("rule").get<std::string>();
    if (rule == "trials")
      p.options.stop = mc::StopRule::Trials;
    else if (rule == "hoeffding")
      p.options.stop = mc::StopRule::Hoeffding;
    else
      throw bad("stop rule '" + rule + "' cannot be sharded");
    if (p.options.stop != mc::StopRule::Trials) p.options.precision = j["stop"].at("precision").get<double>();
    p.options.confidence = j.at("confidence").get<double>();
    const auto method = mc::parse_interval_method(j.at("interval").get<std::string>());
    if (!method) throw bad("unknown interval method");
    p.options.interval = *method;
    p.planned = j.at("planned_trials").get<std::uint64_t>();
    if (p.options.stop == mc::StopRule::Trials) p.options.trials = p.planned;
    const json& s = j.at("shard");
    p.shard.index = s.at("index").get<std::uint64_t>();
    p.shard.count = s.at("count").get<std::uint64_t>();
    p.range.first = s.at("first").get<std::uint64_t>();
    p.range.last = s.at("last").get<std::uint64_t>();
    const json& c = j.at("counts");
    p.counts.trials = c.at("trials").get<std::uint64_t>();
    p.counts.successes = c.at("successes").get<std::uint64_t>();
    p.counts.failures = c.at("failures").get<std::uint64_t>();
    p.counts.timeouts = c.at("timeouts").get<std::uint64_t>();
    p.counts.stuck = c.at("stuck").get<std::uint64_t>();
    p.counts.ended = c.at("ended").get<std::uint64_t>();
    p.counts.rounds_sum = parse_u128(c.at("rounds_sum").get<std::string>());
    p.counts.rounds_squares = parse_u128(c.at("rounds_squares").get<std::string>());
    p.counts.rounds_simulated = c.at("rounds_simulated").get<std::uint64_t>();
    p.counts.reached = c.at("reached").get<std::vector<std::uint64_t>>();
    p.counts.ended_in = c.at("ended_in").get<std::vector<std::uint64_t>>();
    p.threads = j.at("threads").get<int>();
    p.interrupted = j.at("interrupted").get<bool>();
    if (p.interrupted && j.at("stopped_by").is_string()) p.stopped_by = j["stopped_by"].get<std::string>();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw bad(std::string("malformed: ") + e.what());
  }
  // What merge relies on, checked once here.
  const std::size_t n = p.model.states.size();
  if (p.model.terminal.size() != n || p.counts.reached.size() != n || p.counts.ended_in.size() != n)
    throw bad("malformed: the per-state counts do not match the model's " + std::to_string(n) + " states");
  if (p.shard.count < 1 || p.shard.index >= p.shard.count || p.range != mc::split_range({0, p.planned}, p.shard.index, p.shard.count))
    throw bad("malformed: shard " + std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count) +
              " does not cover the trials it should");
  if (!(p.options.confidence > 0.0 && p.options.confidence < 1.0) || p.options.max_rounds < 1 || p.robots < 1)
    throw bad("malformed: confidence, max_rounds or robots out of range");
  if (p.counts.successes + p.counts.failures + p.counts.timeouts != p.counts.trials || p.counts.trials > p.range.size())
    throw bad("malformed: the outcome counts do not add up to the trials");
  return p;
}

}  // namespace mrsc::cli
