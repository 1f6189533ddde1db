// The flat theta of stage 3: names, scales, get/set round trip and limits.
#include "dmptk/dmp/theta.hpp"
#include "dmptk/core/error.hpp"

#include <gtest/gtest.h>

namespace dmptk {
namespace {

Dmp two_dof() {
  Dmp d;
  d.dofs = {"a", "b"};
  d.tau = 0.8;
  d.y0 = Eigen::Vector2d(0, 1);
  d.g = Eigen::Vector2d(0.5, 0.7);
  d.w.resize(3, 2);
  d.w << 3, 0, -4, 0, 0, 0;
  d.parameters = {{"release", 0.4}};
  return d;
}

TEST(Theta, NamesAndScalesByGroup) {
  const ThetaLayout layout(two_dof(), {"w", "g", "tau", "release"});
  const std::vector<std::string> names = {"w1.a", "w2.a", "w3.a", "w1.b", "w2.b",
                                          "w3.b", "g.a",  "g.b",  "tau",  "release"};
  EXPECT_EQ(layout.names(), names);
  Eigen::VectorXd scale(10);
  // w.a: RMS of (3, -4, 0) = 5 / sqrt(3); w.b all zero -> 1; g: max |g - y0| = 0.5; tau; |release|.
  scale << 5 / std::sqrt(3.0), 5 / std::sqrt(3.0), 5 / std::sqrt(3.0), 1, 1, 1, 0.5, 0.5, 0.8, 0.4;
  EXPECT_LT((layout.scale() - scale).norm(), 1e-15);
  EXPECT_EQ(layout.group(0), "w");
  EXPECT_EQ(layout.group(9), "release");
}

TEST(Theta, GetSetRoundTrip) {
  Dmp d = two_dof();
  const ThetaLayout layout(d, {"g", "w"});
  Eigen::VectorXd theta = layout.get(d);
  theta[0] = 9;       // g.a
  theta[2 + 4] = -2;  // w2.b
  layout.set(theta, d);
  EXPECT_EQ(d.g[0], 9);
  EXPECT_EQ(d.w(1, 1), -2);
  EXPECT_EQ(layout.get(d), theta);
  EXPECT_EQ(d.y0, two_dof().y0);  // never learned
}

TEST(Theta, LimitsOfTauAndRelease) {
  Dmp d = two_dof();
  const ThetaLayout layout(d, {"tau", "release"});
  layout.set(Eigen::Vector2d(-1, 1.5), d);
  EXPECT_DOUBLE_EQ(d.tau, 0.8e-3);
  EXPECT_EQ(d.parameters[0].second, 1);
  layout.set(Eigen::Vector2d(0.5, -0.2), d);
  EXPECT_EQ(d.tau, 0.5);
  EXPECT_EQ(d.parameters[0].second, 0);
}

TEST(Theta, UnknownOrRepeatedGroupsAreUsageErrors) {
  EXPECT_THROW(ThetaLayout(two_dof(), {"y0"}), Error);
  EXPECT_THROW(ThetaLayout(two_dof(), {"w", "w"}), Error);
  EXPECT_THROW(ThetaLayout(two_dof(), {}), Error);
  Dmp no_release = two_dof();
  no_release.parameters.clear();
  EXPECT_THROW(ThetaLayout(no_release, {"release"}), Error);
}

}  // namespace
}  // namespace dmptk
