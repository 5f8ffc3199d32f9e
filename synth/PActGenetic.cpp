// Method 4 with the genetic algorithm of Fig. 4.7: chromosomes are the probabilities of the baseline's
// Act rules on a grid of 10^-digits; fitness is the objective by the evaluator, cached per chromosome.
#include "mrsc/synth/PActGenetic.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/synth/ControllerDraft.hpp"
#include "mrsc/synth/RunMeter.hpp"
#include "mrsc/synth/DActNoISNoComm.hpp"
#include "mrsc/synth/Random.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

namespace mrsc::synth {
namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

using Chromosome = std::vector<long>;  // k_i: rule i has probability k_i / 10^digits

struct Scored {
  double fitness = 0.0, value = 0.0;
  std::optional<double> rounds;
};

}  // namespace

GenerationPlan generation_plan(const GeneticOptions& o) {
  GenerationPlan p;
  p.elite = std::max(1, static_cast<int>(std::lround(o.elite / 100.0 * o.population)));
  p.mutation = static_cast<int>(std::lround(o.mutation / 100.0 * o.population));
  p.crossover = static_cast<int>(std::lround(o.crossover / 100.0 * o.population));
  if (p.elite + p.mutation + p.crossover > o.population)
    throw InputError("--elite, --mutation and --crossover make " + std::to_string(p.elite + p.mutation + p.crossover) +
                     " chromosomes a generation, more than --population " + std::to_string(o.population));
  p.immigrants = o.population - p.elite - p.mutation - p.crossover;
  return p;
}

SynthesisResult synthesize_pact_genetic(const Model& model, const SynthOptions& options, Evaluator& evaluator) {
  const RunMeter meter(evaluator);
  SynthesisResult out;
  out.method = Method::PActNoISNoComm;
  const std::vector<ActRule> base = baseline_rules(model, options.baseline, &out.decisions);
  if (base.empty()) throw InputError("the baseline (Fig. 4.4) has no Act rule: there is nothing for the genetic algorithm to tune");
  const GeneticOptions& go = options.genetic;
  const GenerationPlan plan = generation_plan(go);
  long steps = 1;
  for (int i = 0; i < options.digits; ++i) steps *= 10;
  const std::size_t n = base.size();
  Rng rng(options.seed);

  auto model_of = [&](const Chromosome& c) {
    ControllerDraft d = act_only_draft(base);
    for (std::size_t i = 0; i < n; ++i) d.act[i].p = Probability(mpq_class(c[i], steps));
    return with_controller(model, d);
  };
  std::map<Chromosome, Scored> cache;
  auto score = [&](const Chromosome& c) -> const Scored& {
    auto it = cache.find(c);
    if (it != cache.end()) return it->second;
    const Evaluation e = evaluator.evaluate(model_of(c));
    Scored s{options.objective.fitness(e), options.objective.value(e), e.expected_rounds};
    return cache.emplace(c, s).first->second;
  };
  auto random_chromosome = [&] {
    Chromosome c(n);
    for (auto& k : c) k = rng.grain(steps);
    return c;
  };
  auto text = [&](const Chromosome& c) {
    std::string t = "(";
    for (std::size_t i = 0; i < n; ++i) t += (i ? ", " : "") + Probability(mpq_class(c[i], steps)).text();
    return t + ")";
  };

  std::vector<Chromosome> pop;
  if (go.seed_baseline) pop.push_back(Chromosome(n, steps));
  while (static_cast<int>(pop.size()) < go.population) pop.push_back(random_chromosome());
  for (const auto& c : pop) score(c);
  const double baseline_fitness = go.seed_baseline ? score(pop.front()).fitness : 0.0;
  out.decisions.push_back({"population",
                           "Fig. 4.7, step 2: " + std::to_string(go.population) + " chromosomes of " + std::to_string(n) +
                               " probabilities each (one per baseline Act rule, on a grid of " + num(1.0 / static_cast<double>(steps)) + ")" +
                               (go.seed_baseline ? ", the first the deterministic baseline (all 1, fitness " + num(baseline_fitness) + "), the others"
                                                 : ", all") +
                               " uniform on (0, 1]. Fitness: " + options.objective.describe() + ". Each generation keeps " +
                               std::to_string(plan.elite) + " elite, adds " + std::to_string(plan.mutation) + " one-gene mutants and " +
                               std::to_string(plan.crossover) + " one-point crossovers of elites" +
                               (plan.immigrants ? " and " + std::to_string(plan.immigrants) + " new random chromosomes" : std::string()) + ".",
                           {}, "", {}});

  auto by_fitness = [&](std::vector<Chromosome>& v) {
    std::stable_sort(v.begin(), v.end(), [&](const Chromosome& a, const Chromosome& b) { return score(a).fitness > score(b).fitness; });
  };
  for (int gen = 1; gen <= go.generations; ++gen) {
    by_fitness(pop);
    std::vector<Chromosome> elite(pop.begin(), pop.begin() + std::min<std::ptrdiff_t>(plan.elite, static_cast<std::ptrdiff_t>(pop.size())));
    std::vector<Chromosome> next = elite;
    for (int i = 0; i < plan.mutation; ++i) {
      Chromosome c = elite[z(rng.below(static_cast<int>(elite.size())))];
      c[z(rng.below(static_cast<int>(n)))] = rng.grain(steps);
      next.push_back(c);
    }
    for (int i = 0; i < plan.crossover; ++i) {
      const Chromosome& a = elite[z(rng.below(static_cast<int>(elite.size())))];
      const Chromosome& b = elite[z(rng.below(static_cast<int>(elite.size())))];
      const std::size_t point = z(rng.below(static_cast<int>(n)));  // a's genes 0..point, then b's
      Chromosome c(n);
      for (std::size_t k = 0; k < n; ++k) c[k] = k <= point ? a[k] : b[k];
      next.push_back(c);
    }
    for (int i = 0; i < plan.immigrants; ++i) next.push_back(random_chromosome());
    double sum = 0;
    for (const auto& c : next) sum += score(c).fitness;
    pop = std::move(next);
    by_fitness(pop);
    out.decisions.push_back({"generation",
                             "Generation " + std::to_string(gen) + ": best fitness " + num(score(pop.front()).fitness) + ", mean " +
                                 num(sum / static_cast<double>(pop.size())) + ", " + std::to_string(cache.size()) +
                                 " distinct chromosomes evaluated so far.",
                             {}, "", {}});
  }
  by_fitness(pop);
  const Chromosome best = pop.front();
  Decision d;
  d.kind = "optimum";
  d.score = "fitness: " + options.objective.describe();
  const Scored& bs = score(best);
  d.text = "Best chromosome " + text(best) + ": " + options.objective.describe() + " = " + num(bs.value) +
           (bs.rounds ? ", E[rounds] = " + num(*bs.rounds) : ", E[rounds] infinite") +
           (go.seed_baseline ? " (baseline fitness " + num(baseline_fitness) + ")" : "") + ". The final population's best five:";
  std::vector<Chromosome> shown;
  for (const auto& c : pop)
    if (std::find(shown.begin(), shown.end(), c) == shown.end() && shown.size() < 5) shown.push_back(c);
  for (const auto& c : shown) d.candidates.push_back({text(c), score(c).fitness, std::nullopt, c == best});
  out.decisions.push_back(d);
  out.model = model_of(best);
  if (std::all_of(best.begin(), best.end(), [&](long k) { return k == steps; }))
    out.decisions.push_back({"note", "The best chromosome is the deterministic baseline: no probabilistic controller found was better.", {}, "", {}});

  out.evaluation = evaluator.evaluate(out.model);
  out.evaluator = evaluator.describe();
  meter.stop(out, evaluator);
  return out;
}

}  // namespace mrsc::synth
