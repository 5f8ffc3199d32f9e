// The mean-field recursion of verifier/analysis/MeanField.hpp. The per-robot steps 2-4 are the
// exact kernel's own (RobotOutcomes), fed with the limit's observation distribution; Eigen holds the
// class vector and the one-round matrix A(y).
#include "mrsc/verifier/analysis/MeanField.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/chain/RobotOutcomes.hpp"
#include "mrsc/world/Compositions.hpp"
#include "mrsc/world/PopulationWorld.hpp"

#include <Eigen/Dense>

#include <chrono>
#include <cmath>

namespace mrsc {
namespace {

// The population world with O replaced by the limit's distribution for the current shares.
class LimitObservations final : public WorldFunctions {
public:
  explicit LimitObservations(const PopulationWorld& inner) : inner_(inner), current_(static_cast<std::size_t>(inner.role_count())) {}
  std::vector<std::vector<ObservationChance<double>>>& current() { return current_; }

  int role_count() const override { return inner_.role_count(); }
  const std::string& role_name(RoleId r) const override { return inner_.role_name(r); }
  std::vector<std::uint32_t> initial_roles() const override { return inner_.initial_roles(); }
  bool roles_matter() const override { return true; }
  void observe(StateId, const std::uint32_t*, RoleId own, std::vector<ObservationChance<Probability>>& out) const override {
    out.clear();
    for (const auto& c : current_[static_cast<std::size_t>(own)]) out.push_back({c.obs, Probability(mpq_class(c.p))});
  }
  void observe(StateId, const std::uint32_t*, RoleId own, std::vector<ObservationChance<double>>& out) const override {
    out = current_[static_cast<std::size_t>(own)];
  }
  const std::vector<ObsId>& possible_observations(StateId s) const override { return inner_.possible_observations(s); }
  void apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<Probability>>& out) const override {
    inner_.apply(s, roles, own, a, out);
  }
  const std::vector<ActionId>& listed_actions(StateId s) const override { return inner_.listed_actions(s); }
  bool inert(StateId s, RoleId own, ActionId a) const override { return inner_.inert(s, own, a); }
  std::optional<Probability> idle_probability(RoleId own, ActionId a) const override { return inner_.idle_probability(own, a); }
  std::vector<ObservationChance<Probability>> observation_profile(StateId s) const override { return inner_.observation_profile(s); }

private:
  const PopulationWorld& inner_;
  std::vector<std::vector<ObservationChance<double>>> current_;
};

}  // namespace

MeanFieldCurves mean_field(const Model& model, long rounds) {
  if (!model.population) throw InputError(SourceLoc{model.file, 0, 0}, "the mean-field limit is for population worlds (world.kind: population)");
  if (!model.controller) throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller to analyse");
  if (rounds < 0 || rounds > 10'000'000) throw InputError("--rounds must be an integer between 0 and 10^7, got " + std::to_string(rounds));
  const auto t0 = std::chrono::steady_clock::now();
  const Population& pop = *model.population;
  const PopulationWorld world(model);
  const auto R = static_cast<std::size_t>(world.role_count());
  const auto M = static_cast<std::size_t>(model.controller->istates.size());
  const std::size_t C = R * M;
  const auto k = static_cast<std::uint32_t>(pop.view_others);

  // The views: every way k seen robots fall into roles, its multinomial coefficient, and what a robot
  // of each role observes on it (a fixed table: only the probabilities change with the shares).
  std::vector<std::vector<std::uint32_t>> views;
  std::vector<double> coefficient;
  std::vector<std::vector<int>> observed;  // [own][view]
  for_each_composition(std::vector<std::uint32_t>(R, k), k, [&](const std::vector<std::uint32_t>& c) {
    views.push_back(c);
    double coef = std::tgamma(k + 1.0);
    for (std::uint32_t x : c) coef /= std::tgamma(x + 1.0);
    coefficient.push_back(coef);
  });
  observed.assign(R, std::vector<int>(views.size()));
  for (std::size_t own = 0; own < R; ++own)
    for (std::size_t v = 0; v < views.size(); ++v) observed[own][v] = world.observation_of_reading(static_cast<RoleId>(own), views[v]);

  LimitObservations limit(world);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(C));
  const auto initial = world.initial_roles();
  for (std::size_t r = 0; r < R; ++r) y(static_cast<Eigen::Index>(r * M + static_cast<std::size_t>(model.controller->initial))) = initial[r] / double(model.robots);

  MeanFieldCurves out;
  out.rounds = rounds;
  for (std::size_t r = 0; r < R; ++r) out.roles.push_back(world.role_name(static_cast<RoleId>(r)));
  out.share.assign(R, std::vector<double>(static_cast<std::size_t>(rounds) + 1, 0.0));
  const auto S = static_cast<std::size_t>(model.state_count());
  out.closest_distance.assign(S, std::numeric_limits<double>::infinity());
  out.closest_round.assign(S, 0);
  Eigen::MatrixXd A(static_cast<Eigen::Index>(C), static_cast<Eigen::Index>(C));
  std::vector<std::uint32_t> dummy(R, 0);
  const StateId s0 = model.task.start;
  for (long t = 0;; ++t) {
    std::vector<double> x(R, 0.0);
    for (std::size_t c = 0; c < C; ++c) x[c / M] += y(static_cast<Eigen::Index>(c));
    for (std::size_t r = 0; r < R; ++r) out.share[r][static_cast<std::size_t>(t)] = x[r];
    for (std::size_t u = 0; u < S; ++u) {
      double d = 0.0;
      for (std::size_t r = 0; r < R; ++r) d += std::fabs(x[r] - pop.targets[u].share[r].get_d());
      if (d < out.closest_distance[u] - 1e-12) out.closest_distance[u] = d, out.closest_round[u] = t;
    }
    if (t == rounds) break;

    // A seen robot is read as role j with pi_j = sum_i x_i q(i, j), q(i, i) = 1 - sum_j q(i, j).
    std::vector<double> pi(R, 0.0);
    for (std::size_t i = 0; i < R; ++i) {
      double keep = 1.0;
      if (!pop.misperceive.empty())
        for (std::size_t j = 0; j < R; ++j)
          if (j != i) {
            pi[j] += x[i] * pop.misperceive[i][j].value();
            keep -= pop.misperceive[i][j].value();
          }
      pi[i] += x[i] * keep;
    }
    // The map keeps the total mass 1; rounding does not, and (sum pi)^k would compound it.
    double total = 0.0;
    for (double v : pi) total += v;
    for (double& v : pi) v /= total;
    std::vector<std::vector<double>> power(R, std::vector<double>(k + 1, 1.0));
    for (std::size_t j = 0; j < R; ++j)
      for (std::uint32_t e = 1; e <= k; ++e) power[j][e] = power[j][e - 1] * pi[j];
    for (std::size_t own = 0; own < R; ++own) {
      std::vector<double> by_obs(static_cast<std::size_t>(model.world.observations.size()), 0.0);
      for (std::size_t v = 0; v < views.size(); ++v) {
        if (observed[own][v] < 0) continue;
        double p = coefficient[v];
        for (std::size_t j = 0; j < R; ++j) p *= power[j][views[v][j]];
        by_obs[static_cast<std::size_t>(observed[own][v])] += p;
      }
      auto& cur = limit.current()[own];
      cur.clear();
      for (ObsId o : world.possible_observations(s0))
        if (by_obs[static_cast<std::size_t>(o)] > 0.0) cur.push_back({o, by_obs[static_cast<std::size_t>(o)]});
    }

    // Steps 2-4 per class; Cr is every message some class with positive mass can send.
    ActTypes types(model, false, true);
    RobotOutcomes<double> robot(model, limit, types);
    const auto& rules = robot.rules(s0);
    const std::uint32_t full = rules.relevant.empty() ? 0u : ((1u << rules.relevant.size()) - 1u);
    std::uint32_t Cr = 0;
    for (std::size_t c = 0; c < C; ++c) {
      if (y(static_cast<Eigen::Index>(c)) <= 0.0) continue;
      const int ctx = robot.context(s0, dummy.data(), static_cast<RoleId>(c / M));
      for (const auto& o : robot.outcomes(ctx, static_cast<IStateId>(c % M), full))
        if (o.message >= 0 && o.p > 0.0) Cr |= 1u << o.message;
    }
    A.setZero();
    for (std::size_t c = 0; c < C; ++c) {
      const auto r = static_cast<RoleId>(c / M);
      const int ctx = robot.context(s0, dummy.data(), r);
      for (const auto& o : robot.outcomes(ctx, static_cast<IStateId>(c % M), Cr)) {
        const auto stay = static_cast<Eigen::Index>(static_cast<std::size_t>(r) * M + static_cast<std::size_t>(o.next));
        if (o.act == kNoAct) {
          A(stay, static_cast<Eigen::Index>(c)) += o.p;
          continue;
        }
        // RobotOutcomes already split off a switch's chance of not taking effect (into kNoAct,
        // WorldFunctions::idle_probability): an act here is a switch that takes effect.
        const RoleId to = world.switch_role(types.action(o.act));
        const auto moved = static_cast<Eigen::Index>(static_cast<std::size_t>(to) * M + static_cast<std::size_t>(o.next));
        A(moved, static_cast<Eigen::Index>(c)) += o.p;
      }
    }
    // Every column of a class with robots is a distribution over the classes they end the round in
    // (a class without robots may send a message outside Cr: its column does not matter).
    const Eigen::RowVectorXd mass = A.colwise().sum();
    for (Eigen::Index i = 0; i < mass.size(); ++i)
      if (y(i) > 0.0 && !(std::fabs(mass(i) - 1.0) <= 1e-9))
        throw AnalysisError("internal check failed: the mean-field round from class " + std::to_string(i) + " has total probability " +
                            std::to_string(mass(i)) + " in round " + std::to_string(t + 1) + "; please report this");
    y = A * y;
    y /= y.sum();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace mrsc
