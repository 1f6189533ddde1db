// traj-compare TRUTH ACTUAL [MAX_PERCENT]: RMS error per DOF of a trajectory
// against a reference, the actual positions linearly interpolated at the
// reference's times (both measured from their first sample), as a percentage of
// the reference's range. Prints one line per DOF; exits 1 if any exceeds MAX_PERCENT.
#include "dmptk/core/table_io.hpp"
#include "dmptk/core/trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: traj-compare TRUTH ACTUAL [MAX_PERCENT]\n");
    return 2;
  }
  try {
    dmptk::Input a = dmptk::Input::open(argv[1]), b = dmptk::Input::open(argv[2]);
    const dmptk::Trajectory truth = dmptk::trajectory_from_table(dmptk::read_one_table(a));
    const dmptk::Trajectory actual = dmptk::trajectory_from_table(dmptk::read_one_table(b));
    const double limit = argc > 3 ? std::atof(argv[3]) : 1e300;
    bool ok = true;
    for (int d = 0; d < truth.dof_count(); ++d) {
      int col = -1;
      for (int k = 0; k < actual.dof_count(); ++k)
        if (actual.dofs[k] == truth.dofs[d]) col = k;
      if (col < 0) {
        std::fprintf(stderr, "traj-compare: %s has no DOF %s\n", argv[2], truth.dofs[d].c_str());
        return 1;
      }
      double sum = 0;
      Eigen::Index k = 0;
      for (Eigen::Index i = 0; i < truth.samples(); ++i) {
        const double t = truth.t[i] - truth.t[0];
        while (k + 2 < actual.samples() && actual.t[k + 1] - actual.t[0] < t) ++k;
        const double t0 = actual.t[k] - actual.t[0], t1 = actual.t[k + 1] - actual.t[0];
        const double u = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
        const double y = (1 - u) * actual.y(k, col) + u * actual.y(k + 1, col);
        sum += std::pow(y - truth.y(i, d), 2);
      }
      const double rms = std::sqrt(sum / static_cast<double>(truth.samples()));
      const double range = truth.y.col(d).maxCoeff() - truth.y.col(d).minCoeff();
      const double percent = 100 * rms / range;
      std::printf("%s rms=%.6g range=%.6g percent=%.4f\n", truth.dofs[d].c_str(), rms, range,
                  percent);
      ok = ok && percent <= limit;
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "traj-compare: %s\n", e.what());
    return 1;
  }
}
