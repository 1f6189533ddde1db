// dmp-generalize's cache in a database: example summaries and GP
// hyperparameters, so that a query need not re-read every example's
// trajectory nor refit the hyperparameters.
//
//   DIR/cache/<key>/<id>.bin   the ExampleSummary of example <id> (binary
//                              table), with the size and modification time of
//                              examples/<id>.csv it was made from
//   DIR/cache/<key>/gp.csv     the GP hyperparameters, with the index revision
//                              and the example ids and GP options they were fitted with
// <key> hashes the model options (basis, constants, rest tail, differentiator).
// An entry is used only if it matches (file size and time, revision); a stale
// or unreadable entry is recomputed. Writing is best effort (a read-only
// database is used without a cache), atomic, and needs no lock: every writer
// would write the same bytes.
#pragma once

#include "dmptk/database.hpp"
#include "dmptk/generalize.hpp"

#include <optional>
#include <string>

namespace dmptk {

class ExampleCache {
 public:
  ExampleCache(std::string dir, const FitOptions& options, const GpOptions& gp);
  ExampleSummary summary(long id, const Eigen::VectorXd& query);
  std::optional<GpHyperparameterSet> hyperparameters(long revision, const std::vector<long>& ids) const;
  void store(long revision, const std::vector<long>& ids, const GpHyperparameterSet& set) const;
  const std::string& directory() const { return cache_; }

 private:
  std::string dir_, cache_;
  FitOptions options_;
  std::string gp_key_;
};

}  // namespace dmptk
