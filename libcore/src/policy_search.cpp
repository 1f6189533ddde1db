#include "dmptk/policy_search.hpp"

#include "dmptk/cmaes.hpp"
#include "dmptk/error.hpp"
#include "dmptk/io.hpp"

#include <algorithm>
#include <limits>

namespace dmptk {

double default_sigma_fraction(const std::string& group) {
  if (group == "w") return 0.1;
  return 0.02;  // g, tau, release and other movement parameters
}

Eigen::VectorXd exploration_sigma(const ThetaLayout& layout, const std::vector<GroupSigma>& overrides) {
  for (const auto& o : overrides) {
    bool found = false;
    for (Eigen::Index i = 0; i < layout.size() && !found; ++i) found = layout.group(i) == o.group;
    if (!found) throw_usage("--sigma: '" + o.group + "' is not a group that --learn learns");
  }
  Eigen::VectorXd sigma(layout.size());
  for (Eigen::Index i = 0; i < layout.size(); ++i) {
    double fraction = default_sigma_fraction(layout.group(i));
    for (const auto& o : overrides)
      if (o.group == layout.group(i)) fraction = o.fraction;
    sigma[i] = fraction * layout.scale()[i];
  }
  return sigma;
}

PolicySearchResult search_policy(const Dmp& start, const ThetaLayout& layout, Rollouts& rollouts,
                                 const PolicySearchOptions& o,
                                 const std::function<void(const std::string&)>& progress) {
  PolicySearchResult best;
  best.dmp = start;
  best.error = std::numeric_limits<double>::infinity();
  Goal goal(o.precision, o.success, o.tolerances);
  Integrator integrator;
  Dmp dmp = start;
  bool done = false;
  // Runs theta, and leaves it as executed (tau and release within their limits): that is what is logged and kept.
  auto run = [&](Eigen::VectorXd& theta, const char* what) {
    layout.set(theta, dmp);
    theta = layout.get(dmp);
    const Rollouts::Result r = rollouts.roll_out(theta, [&] { return movement_table(integrator, dmp, o.dt); });
    ++best.rollouts;
    const bool success = goal.reached(rollouts, r);
    if (becomes_result(success, r.error, best.reached, best.error)) {
      best.dmp = dmp;
      best.error = r.error;
      best.reached = success;
    }
    if (success || best.rollouts >= o.max_rollouts) done = true;
    if (progress) {
      std::string text = "roll-out ";
      text.append(std::to_string(rollouts.count())).append(r.replayed ? " (from the log)" : "").append(" (");
      text.append(what).append("): error ").append(format_number(r.error));
      text.append(", best ").append(format_number(best.error)).append(success ? ", reached" : "");
      progress(text);
    }
    // A return that underflows counts as the smallest positive one (PoWER needs r > 0).
    return std::pair{r.error, std::max(r.reward, std::numeric_limits<double>::min())};
  };
  Eigen::VectorXd theta0 = layout.get(start);
  const Eigen::VectorXd sigma = exploration_sigma(layout, o.sigma);
  const auto [error0, reward0] = run(theta0, "start");
  if (done) return best;
  Eigen::VectorXd theta(theta0.size());
  if (o.method == PolicyMethod::power) {
    Power power(theta0, sigma, o.power, o.seed);
    power.reserve(std::min<long>(o.max_rollouts, 4096));  // it grows by doubling past this
    power.add(theta0, reward0);
    int since_update = 0;
    while (!done && best.rollouts < o.max_rollouts - 1) {
      theta = power.explore();
      const double reward = run(theta, "exploration").second;
      power.add(theta, reward);
      if (++since_update == o.rollouts_per_update) {
        power.update();
        since_update = 0;
      }
    }
    best.updates = power.updates();
    theta = power.mean();
  } else {
    Cmaes cmaes(theta0, sigma, 1.0, o.population, o.seed);
    while (!done && best.rollouts < o.max_rollouts - 1) {
      theta = cmaes.ask();
      cmaes.tell(run(theta, "exploration").first);
    }
    best.updates = cmaes.generations();
    theta = cmaes.mean();
  }
  if (!done) best.mean_error = run(theta, "mean").first;
  return best;
}

}  // namespace dmptk
