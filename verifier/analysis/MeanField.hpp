// The mean-field (macroscopic) limit of a population world: the shares of robots per (role, internal
// state) as N -> infinity follow a deterministic recursion of the same round (Lerman, Jones,
// Galstyan, Mataric 2006 validate such rate equations on the multi-foraging domain).
#pragma once

#include "mrsc/model/Model.hpp"

#include <string>
#include <vector>

namespace mrsc {

struct MeanFieldCurves {
  long rounds = 0;
  std::vector<std::string> roles;
  std::vector<std::vector<double>> share;  // [role][t], t = 0..rounds
  // Per task state: the least L1 distance sum_r |share_r(t) - target_r| over the rounds, and the
  // first round that attains it (the limit has no task verdict: a target is met or approached).
  std::vector<double> closest_distance;
  std::vector<long> closest_round;
  double seconds = 0.0;
};

// y_{t+1} = A(y_t) y_t over classes (role, internal state): a robot's view of view.others robots is
// multinomial with the shares read (misperception included), Cr is every message sent with positive
// mass, and a switch moves mass with its probability; the order of step 5 and the task's verdict
// vanish in the limit. Population worlds only (InputError otherwise).
MeanFieldCurves mean_field(const Model& model, long rounds);

}  // namespace mrsc
