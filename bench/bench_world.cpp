// The simulated world's parts (issue 3 targets: track-ball >= 1,000 fits/s;
// throw-sim >= 10,000 roll-outs/s needs the flight to cost far less than 100 us).
#include "dmptk/ballistics.hpp"
#include "dmptk/cup.hpp"
#include "dmptk/rng.hpp"
#include "dmptk/tracking.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using Eigen::Vector3d;

void BM_FlightCrossing(benchmark::State& state) {
  dmptk::FlightOptions o;
  o.drag = state.range(0) != 0;
  const Vector3d p0(0.3, 0, 1.2), v0(4.5, 0.1, 3.0);
  for (auto _ : state) benchmark::DoNotOptimize(dmptk::plane_crossing(p0, v0, o));
  state.SetLabel(o.drag ? "quadratic drag, RK4 1 ms" : "closed form");
}
BENCHMARK(BM_FlightCrossing)->Arg(0)->Arg(1)->Name("Flight/crossing");

// 120 Hz observations of a 3 m throw, 5 mm noise, 5 % outliers.
void BM_BallisticFit(benchmark::State& state) {
  dmptk::Rng rng(7);
  const Vector3d p0(0.3, 0, 1.2), v0(4.2, 0, 3.0);
  const double landing_time = dmptk::plane_crossing(p0, v0, dmptk::FlightOptions{}).time;
  const int n = static_cast<int>(landing_time * 120);
  Eigen::VectorXd t(n);
  Eigen::MatrixXd xyz(n, 3);
  for (int i = 0; i < n; ++i) {
    Vector3d p, v;
    t[i] = i / 120.0;
    dmptk::flight_state(p0, v0, t[i], dmptk::FlightOptions{}, p, v);
    for (int k = 0; k < 3; ++k) p[k] += 0.005 * rng.normal() + (rng.uniform() < 0.05 ? rng.uniform() - 0.5 : 0);
    xyz.row(i) = p.transpose();
  }
  dmptk::TrackOptions o;
  o.loss = static_cast<dmptk::RobustLoss>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(dmptk::fit_ballistic(t, xyz, o));
  state.SetLabel(std::to_string(n) + " observations, loss " + dmptk::to_string(o.loss));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BallisticFit)->Arg(0)->Arg(1)->Arg(2)->Name("Track/fit")->Unit(benchmark::kMicrosecond);

// A 2.4 s ball-in-a-cup swing at the default 1e-4 s step (24,000 steps).
void BM_CupSwing(benchmark::State& state) {
  const int n = 1201;
  Eigen::VectorXd t(n), x(n), z(n);
  auto mj = [](double s) {
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s * (10 - 15 * s + 6 * s * s);
  };
  for (int i = 0; i < n; ++i) {
    t[i] = i * 0.002;
    x[i] = -0.44 * mj(t[i] / 0.25) + 0.44 * mj((t[i] - 0.25) / 0.35);
    z[i] = 0.3 * mj((t[i] - 0.45) / 0.4);
  }
  const dmptk::CupWorld world;
  for (auto _ : state) benchmark::DoNotOptimize(dmptk::simulate_cup(t, x, z, world));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CupSwing)->Name("Cup/swing_2.4s")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
