// FK + tool Jacobian for the 7-joint Panda, ramo and orocos-kdl in the same run.
#include <benchmark/benchmark.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "../support/kdl_from_urdf.hpp"
#include "../support/robots.hpp"
#include "ramo/config/urdf_loader.hpp"

namespace {

const std::string kUrdf = ramo::test::sourcePath("config/robots/panda.urdf");

std::vector<ramo::Chain<7>::VecJ> configurations(const ramo::Chain<7>& c) {
  std::mt19937_64 rng(7);
  std::vector<ramo::Chain<7>::VecJ> out;
  for (int i = 0; i < 256; ++i) out.push_back(ramo::test::randomConfiguration(c, rng));
  return out;
}

void BM_Ramo_FkJacobian7(benchmark::State& st) {
  const auto chain = ramo::config::loadChain<7>(kUrdf, "panda_link0", "panda_link8");
  const auto qs = configurations(chain);
  ramo::ChainData<7> d;
  ramo::Chain<7>::Jacobian J;
  std::size_t i = 0;
  for (auto _ : st) {
    ramo::forwardKinematics(chain, d, qs[i++ & 255]);
    ramo::toolJacobian(d, chain, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::DoNotOptimize(d.tool.p.data());
  }
}
BENCHMARK(BM_Ramo_FkJacobian7);

void BM_Kdl_FkJacobian7(benchmark::State& st) {
  const auto chain = ramo::config::loadChain<7>(kUrdf, "panda_link0", "panda_link8");
  const auto qs = configurations(chain);
  const KDL::Chain kc = ramo::test::kdlChainFromUrdf(kUrdf, "panda_link0", "panda_link8");
  KDL::ChainFkSolverPos_recursive fk(kc);
  KDL::ChainJntToJacSolver jac(kc);
  std::vector<KDL::JntArray> kqs;
  for (const auto& q : qs) {
    KDL::JntArray a(7);
    for (unsigned j = 0; j < 7; ++j) a(j) = q[static_cast<int>(j)];
    kqs.push_back(a);
  }
  KDL::Frame f;
  KDL::Jacobian J(7);
  std::size_t i = 0;
  for (auto _ : st) {
    const KDL::JntArray& q = kqs[i++ & 255];
    fk.JntToCart(q, f);
    jac.JntToJac(q, J);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::DoNotOptimize(&f);
  }
}
BENCHMARK(BM_Kdl_FkJacobian7);

}  // namespace

BENCHMARK_MAIN();
