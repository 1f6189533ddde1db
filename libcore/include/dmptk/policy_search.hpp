// Stage 3 (section IV): reinforcement learning of theta itself, outside the
// manifold of the examples, by PoWER (eq. 13; the paper's choice) or CMA-ES
// (our baseline). Roll-out 1 is the start as given; then one exploration per
// roll-out; when the budget ends without reaching the goal, its last roll-out
// is the learner's mean (PoWER's theta_m, CMA-ES's m) without exploration
// noise. The result is the best theta executed, and its error is that
// execution's.
#pragma once

#include "dmptk/power.hpp"
#include "dmptk/rollouts.hpp"
#include "dmptk/theta.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace dmptk {

enum class PolicyMethod { power, cmaes };

// Exploration sigma of a group as a fraction of its scale (ThetaLayout::scale).
struct GroupSigma {
  std::string group;
  double fraction;
};
double default_sigma_fraction(const std::string& group);

struct PolicySearchOptions {
  PolicyMethod method = PolicyMethod::power;
  std::vector<GroupSigma> sigma;  // overrides of default_sigma_fraction
  PowerOptions power;
  int rollouts_per_update = 1;    // PoWER
  int population = 0;             // CMA-ES's lambda; 0: 4 + floor(3 ln n)
  double precision = 0.01;
  long max_rollouts = 200;
  std::string success;            // as manifold-learn --success
  std::vector<Goal::Tolerance> tolerances;  // instead of precision, if any
  double dt = -1;                 // roll-out sample interval; <= 0: the DMP's sample_dt
  std::uint64_t seed = 1;
};

struct PolicySearchResult {
  Dmp dmp;                 // the best theta executed
  double error = 0;        // its roll-out's
  double mean_error = -1;  // the final noise-free evaluation of the mean's, if it was made
  long rollouts = 0, updates = 0;
  bool reached = false;
};

// Per entry of `layout`: sigma_0 = fraction x scale.
Eigen::VectorXd exploration_sigma(const ThetaLayout& layout, const std::vector<GroupSigma>& overrides);

PolicySearchResult search_policy(const Dmp& start, const ThetaLayout& layout, Rollouts& rollouts,
                                 const PolicySearchOptions& options,
                                 const std::function<void(const std::string&)>& progress);

}  // namespace dmptk
