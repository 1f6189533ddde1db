#include "dmptk/differentiate.hpp"

#include "dmptk/error.hpp"

#include <Eigen/QR>

#include <cmath>
#include <vector>

namespace dmptk {

namespace {

// Rows 1 and 2 of the least-squares inverse of the window's Vandermonde matrix,
// scaled to first and second derivative filters at offset position `at`.
void window_filters(const Eigen::VectorXd& t, Eigen::Index start, Eigen::Index size, Eigen::Index at, int degree,
                    Eigen::RowVectorXd& d1, Eigen::RowVectorXd& d2) {
  const double scale = (t[start + size - 1] - t[start]) / static_cast<double>(size - 1);
  Eigen::MatrixXd v(size, degree + 1);
  for (Eigen::Index i = 0; i < size; ++i) {
    const double u = (t[start + i] - t[start + at]) / scale;
    double p = 1;
    for (int l = 0; l <= degree; ++l) {
      v(i, l) = p;
      p *= u;
    }
  }
  const Eigen::MatrixXd pinv = v.colPivHouseholderQr().solve(Eigen::MatrixXd::Identity(size, size));
  d1 = degree >= 1 ? Eigen::RowVectorXd(pinv.row(1) / scale) : Eigen::RowVectorXd::Zero(size);
  d2 = degree >= 2 ? Eigen::RowVectorXd(2.0 * pinv.row(2) / (scale * scale)) : Eigen::RowVectorXd::Zero(size);
}

bool uniform(const Eigen::VectorXd& t) {
  const Eigen::Index n = t.size();
  const double mean = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  for (Eigen::Index i = 1; i < n; ++i)
    if (std::abs((t[i] - t[i - 1]) - mean) > 1e-6 * mean) return false;
  return true;
}

}  // namespace

void differentiate(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, const DifferentiatorOptions& options,
                   Eigen::MatrixXd& yd, Eigen::MatrixXd& ydd) {
  const Eigen::Index n = t.size();
  if (n < 2) throw_data("", "differentiation needs at least two samples");
  if (options.half_window < 1 || options.degree < 1) throw_usage("differentiator needs half_window >= 1 and degree >= 1");
  const Eigen::Index size = std::min<Eigen::Index>(2 * options.half_window + 1, n);
  const int degree = static_cast<int>(std::min<Eigen::Index>(options.degree, size - 1));
  const Eigen::Index k = options.half_window;
  yd.resize(n, y.cols());
  ydd.resize(n, y.cols());
  // On an even grid the filters depend only on the sample's place in its window.
  const bool even = uniform(t);
  std::vector<Eigen::RowVectorXd> cache1(static_cast<std::size_t>(size)), cache2(static_cast<std::size_t>(size));
  std::vector<bool> cached(static_cast<std::size_t>(size), false);
  Eigen::RowVectorXd d1, d2;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index start = std::clamp<Eigen::Index>(j - k, 0, n - size);
    const Eigen::Index at = j - start;
    const auto slot = static_cast<std::size_t>(at);
    if (even && cached[slot]) {
      d1 = cache1[slot];
      d2 = cache2[slot];
    } else {
      window_filters(t, start, size, at, degree, d1, d2);
      if (even) {
        cache1[slot] = d1;
        cache2[slot] = d2;
        cached[slot] = true;
      }
    }
    yd.row(j).noalias() = d1 * y.middleRows(start, size);
    ydd.row(j).noalias() = d2 * y.middleRows(start, size);
  }
}

}  // namespace dmptk
