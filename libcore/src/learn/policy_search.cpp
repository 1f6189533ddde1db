#include "dmptk/learn/policy_search.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"
#include "dmptk/learn/cmaes.hpp"

#include <algorithm>
#include <limits>

namespace dmptk {

const char* to_string(PolicyMethod method) {
  switch (method) {
    case PolicyMethod::power: return "power";
    case PolicyMethod::cmaes: return "cmaes";
    case PolicyMethod::model: return "model";
  }
  return "?";
}

double default_sigma_fraction(const std::string& group) {
  if (group == "w") return 0.1;
  return 0.02;  // g, tau, release and other movement parameters
}

Eigen::VectorXd exploration_sigma(const ThetaLayout& layout,
                                  const std::vector<GroupSigma>& overrides) {
  for (const auto& o : overrides) {
    bool found = false;
    for (Eigen::Index i = 0; i < layout.size() && !found; ++i) found = layout.group(i) == o.group;
    if (!found)
      throw_usage(parameter("sigma", "the exploration sigma") + ": '" + o.group +
                  "' is not a group that " + parameter("learn", "the learned groups") + " learns");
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

PolicySearchResult search_policy(const Dmp& start, const ThetaLayout& layout, Search& search,
                                 const PolicySearchOptions& o) {
  PolicySearchResult best;
  Dmp dmp = start;
  // A return that underflows counts as the smallest positive one (PoWER needs r > 0).
  auto reward_of = [](const Search::Trial& r) {
    return std::max(r.reward, std::numeric_limits<double>::min());
  };
  // Runs theta, and leaves it as executed (tau and release within their limits): that is what is
  // logged and kept.
  Search::Trial last;  // the last run()'s
  auto run = [&](Eigen::VectorXd& theta, const char* what) {
    layout.set(theta, dmp);
    theta = layout.get(dmp);
    const Search::Trial r = last = search.roll_out(theta, dmp, what);
    return std::pair{r.error, reward_of(r)};
  };
  // The candidate theta, as it will be executed.
  auto candidate = [&](const Eigen::VectorXd& theta, const char* what) {
    Search::Candidate c{theta, dmp, what};
    layout.set(theta, c.dmp);
    c.parameters = layout.get(c.dmp);
    return c;
  };
  auto result = [&] {
    const Search::Best& b = search.best();
    best.dmp = b.parameters.size() ? b.dmp : start;
    best.error = b.error;
    best.reached = b.reached;
    best.rollouts = search.rollouts();
    return best;
  };
  Eigen::VectorXd theta0 = layout.get(start);
  const Eigen::VectorXd sigma = exploration_sigma(layout, o.sigma);
  const auto [error0, reward0] = run(theta0, "start");
  if (search.done()) return result();
  Eigen::VectorXd theta(theta0.size());
  if (o.method == PolicyMethod::power) {
    Power power(theta0, sigma, o.power, o.seed);
    power.reserve(std::min<long>(search.max_rollouts(), 4096));  // it grows by doubling past this
    power.add(theta0, reward0);
    int since_update = 0;
    while (!search.done() && search.movements_left() > 1) {
      // The explorations until the next update are independent: one batch.
      std::vector<Search::Candidate> batch;
      const long size =
          std::min<long>(o.rollouts_per_update - since_update, search.movements_left() - 1);
      for (long k = 0; k < size; ++k) batch.push_back(candidate(power.explore(), "exploration"));
      const std::vector<Search::Trial> trials = search.roll_out_batch(batch);
      for (std::size_t k = 0; k < trials.size(); ++k) {
        power.add(batch[k].parameters, reward_of(trials[k]));
        if (++since_update == o.rollouts_per_update) {
          power.update();
          since_update = 0;
        }
      }
    }
    best.updates = power.updates();
    theta = power.mean();
  } else if (o.method == PolicyMethod::model) {
    // The residual sqrt(w) (o - t) over the target's columns: its norm is the error.
    const Target& target = search.target();
    auto residual = [&](const Search::Trial& t) -> Eigen::VectorXd {
      return target.weights.cwiseSqrt().cwiseProduct(search.targeted(t.outcome) - target.values);
    };
    SubspaceModel model(theta0, sigma, residual(last), o.model, o.seed);
    while (!search.done()) {
      std::vector<Search::Candidate> batch;
      for (const Eigen::VectorXd& theta : model.propose())
        batch.push_back(candidate(theta, model.probing() ? "probe" : "step"));
      const std::vector<Search::Trial> trials = search.roll_out_batch(batch);
      std::vector<Eigen::VectorXd> thetas, residuals;
      for (std::size_t k = 0; k < trials.size(); ++k) {
        thetas.push_back(batch[k].parameters);
        residuals.push_back(residual(trials[k]));
      }
      model.tell(thetas, residuals);
    }
    best.updates = model.updates();
    return result();
  } else {
    Cmaes cmaes(theta0, sigma, 1.0, o.population, o.seed);
    while (!search.done() && search.movements_left() > 1) {
      // The rest of the generation is independent: one batch.
      std::vector<Search::Candidate> batch;
      const long size = std::min<long>(cmaes.unasked(), search.movements_left() - 1);
      for (long k = 0; k < size; ++k) batch.push_back(candidate(cmaes.ask(), "exploration"));
      for (const Search::Trial& trial : search.roll_out_batch(batch)) cmaes.tell(trial.error);
    }
    best.updates = cmaes.generations();
    theta = cmaes.mean();
  }
  if (!search.done()) best.mean_error = run(theta, "mean").first;
  return result();
}

}  // namespace dmptk
