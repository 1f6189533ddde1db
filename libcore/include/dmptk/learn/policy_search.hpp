// Stage 3 (section IV): reinforcement learning of theta itself, outside the
// manifold of the examples, by PoWER (eq. 13; the paper's choice) or CMA-ES
// (our baseline), or a model-based local step (subspace_model.hpp, ours). Roll-out 1 is the start as given; then one exploration per
// roll-out; when the budget ends without reaching the goal, its last roll-out
// is the learner's mean (PoWER's theta_m, CMA-ES's m) without exploration
// noise (the model has no mean: it steps until the budget ends). The result is the best theta executed, and its error is that
// execution's.
#pragma once

#include "dmptk/dmp/theta.hpp"
#include "dmptk/learn/power.hpp"
#include "dmptk/learn/search.hpp"
#include "dmptk/learn/subspace_model.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dmptk {

enum class PolicyMethod { power, cmaes, model };
const char* to_string(PolicyMethod method);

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
  int rollouts_per_update = 1;  // PoWER
  int population = 0;           // CMA-ES's lambda; 0: 4 + floor(3 ln n)
  ModelOptions model;           // the model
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
Eigen::VectorXd exploration_sigma(const ThetaLayout& layout,
                                  const std::vector<GroupSigma>& overrides);

// The roll-outs go through `search` (its goal, budget and log); its parameters are theta.
PolicySearchResult search_policy(const Dmp& start, const ThetaLayout& layout, Search& search,
                                 const PolicySearchOptions& options);

}  // namespace dmptk
