#include "dmptk/core/differentiate.hpp"

#include "dmptk/core/error.hpp"

#include <Eigen/QR>

#include <cmath>
#include <vector>

namespace dmptk {

namespace {

// Rows 1 and 2 of the least-squares inverse of the window's Vandermonde matrix,
// scaled to first and second derivative filters at offset position `at`.
void window_filters(const Eigen::VectorXd& t, Eigen::Index start, Eigen::Index size,
                    Eigen::Index at, int degree, Eigen::RowVectorXd& d1, Eigen::RowVectorXd& d2) {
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
  d2 = degree >= 2 ? Eigen::RowVectorXd(2.0 * pinv.row(2) / (scale * scale))
                   : Eigen::RowVectorXd::Zero(size);
}

bool uniform(const Eigen::VectorXd& t) {
  const Eigen::Index n = t.size();
  const double mean = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  for (Eigen::Index i = 1; i < n; ++i)
    if (std::abs((t[i] - t[i - 1]) - mean) > 1e-6 * mean) return false;
  return true;
}

}  // namespace

void differentiate(const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                   const DifferentiatorOptions& options, Eigen::MatrixXd& yd,
                   Eigen::MatrixXd& ydd) {
  const Eigen::Index n = t.size();
  if (n < 2) throw_data("", "differentiation needs at least two samples");
  if (options.half_window < 1 || options.degree < 1)
    throw_usage("differentiator needs half_window >= 1 and degree >= 1");
  const Eigen::Index size = std::min<Eigen::Index>(2 * options.half_window + 1, n);
  const int degree = static_cast<int>(std::min<Eigen::Index>(options.degree, size - 1));
  const Eigen::Index k = options.half_window;
  yd.resize(n, y.cols());
  ydd.resize(n, y.cols());
  // On an even grid the filters depend only on the sample's place in its window.
  const bool even = uniform(t);
  std::vector<Eigen::RowVectorXd> cache1(static_cast<std::size_t>(size)),
      cache2(static_cast<std::size_t>(size));
  std::vector<bool> cached(static_cast<std::size_t>(size), false);
  Eigen::RowVectorXd own1, own2;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index start = std::clamp<Eigen::Index>(j - k, 0, n - size);
    const auto slot = static_cast<std::size_t>(j - start);
    const Eigen::RowVectorXd* d1 = &own1;
    const Eigen::RowVectorXd* d2 = &own2;
    if (even) {
      if (!cached[slot]) {
        window_filters(t, start, size, j - start, degree, cache1[slot], cache2[slot]);
        cached[slot] = true;
      }
      d1 = &cache1[slot];
      d2 = &cache2[slot];
    } else {
      window_filters(t, start, size, j - start, degree, own1, own2);
    }
    for (Eigen::Index c = 0; c < y.cols(); ++c) {
      double first = 0, second = 0;
      for (Eigen::Index i = 0; i < size; ++i) {
        first += (*d1)[i] * y(start + i, c);
        second += (*d2)[i] * y(start + i, c);
      }
      yd(j, c) = first;
      ydd(j, c) = second;
    }
  }
}

}  // namespace dmptk
