// Goal pose + Jacobians (eq. 9-10) per cycle, for the shipped tasks; anchored against
// FK + tool Jacobian of the 6-joint UR10e chain in the same run (the other per-cycle
// geometry the controller evaluates), and against finite differences of the goal pose
// (what the analytic Jacobians replace: 2 (2 + T) + 1 evaluations).
#include <benchmark/benchmark.h>

#include "../support/chains.hpp"
#include "../support/manifolds.hpp"
#include "../support/robots.hpp"
#include "ramo/config/task_manifold_loader.hpp"

namespace {

using namespace ramo;

template <int T>
std::vector<typename manifold::AllowableManifold<T>::Chi> samples(const manifold::AllowableManifold<T>& m) {
  std::vector<typename manifold::AllowableManifold<T>::Chi> out;
  typename manifold::AllowableManifold<T>::Chi c;
  for (std::uint64_t i = 0; out.size() < 256; ++i)
    if (manifold::sampleChi(m, i, c)) out.push_back(c);
  return out;
}

template <int T>
void goalPoseBench(benchmark::State& st, const char* task) {
  const auto tm = config::loadTaskManifold<T>(test::sourcePath(task));
  const auto chis = samples(tm.manifold);
  manifold::GoalPose<T> gp;
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(manifold::goalPose(tm.manifold, tm.object_pose, chis[i++ & 255], gp));
    benchmark::DoNotOptimize(gp.dw_dchi.data());
  }
}

void BM_GoalPose_GripperCylinder(benchmark::State& st) { goalPoseBench<3>(st, "config/tasks/gripper_cylinder.yaml"); }
BENCHMARK(BM_GoalPose_GripperCylinder);
void BM_GoalPose_SuctionSphere(benchmark::State& st) { goalPoseBench<1>(st, "config/tasks/suction_sphere.yaml"); }
BENCHMARK(BM_GoalPose_SuctionSphere);

void BM_GoalPoseFiniteDifferences_GripperCylinder(benchmark::State& st) {
  const auto tm = config::loadTaskManifold<3>(test::sourcePath("config/tasks/gripper_cylinder.yaml"));
  const auto chis = samples(tm.manifold);
  manifold::GoalPose<3> gp, g1, g0;
  Eigen::Matrix<double, 6, 5> J;
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& chi = chis[i++ & 255];
    benchmark::DoNotOptimize(manifold::goalPose(tm.manifold, tm.object_pose, chi, gp));
    for (int k = 0; k < 5; ++k) {
      auto cp = chi, cm = chi;
      cp[k] += 1e-6;
      cm[k] -= 1e-6;
      (void)manifold::goalPose(tm.manifold, tm.object_pose, cp, g1);
      (void)manifold::goalPose(tm.manifold, tm.object_pose, cm, g0);
      J.col(k) << (g1.p - g0.p) / 2e-6, so3::log(g1.R * g0.R.transpose()) / 2e-6;
    }
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_GoalPoseFiniteDifferences_GripperCylinder);

void BM_ManifoldRows_GripperCylinder(benchmark::State& st) {
  const auto tm = config::loadTaskManifold<3>(test::sourcePath("config/tasks/gripper_cylinder.yaml"));
  const auto chis = samples(tm.manifold);
  manifold::ManifoldRows<3> rows;
  std::size_t i = 0;
  for (auto _ : st) {
    manifold::manifoldRows(tm.manifold, chis[i++ & 255], rows);
    benchmark::DoNotOptimize(rows.rows.data());
  }
}
BENCHMARK(BM_ManifoldRows_GripperCylinder);

void BM_Anchor_FkJacobianUr10e(benchmark::State& st) {
  Chain<6> c;
  if (buildChain(test::ur10eDescription(), c) != ChainStatus::kOk) st.SkipWithError("chain");
  std::mt19937_64 rng(7);
  std::vector<Chain<6>::VecJ> qs;
  for (int k = 0; k < 256; ++k) qs.push_back(test::randomConfiguration(c, rng));
  ChainData<6> d;
  Chain<6>::Jacobian J;
  std::size_t i = 0;
  for (auto _ : st) {
    forwardKinematics(c, d, qs[i++ & 255]);
    toolJacobian(d, c, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_Anchor_FkJacobianUr10e);

}  // namespace

BENCHMARK_MAIN();
