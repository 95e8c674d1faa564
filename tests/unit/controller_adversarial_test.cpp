// Adversarial worst cases of Controller<SuctionDims> (issue 11, tests/support/adversarial.hpp,
// docs/adversarial.md): for every case, 2000 closed-loop cycles on the kinematic plant with
// - no crash, every QP within the iteration cap (warm and cold started),
// - every command either the QP's (optimal, or the cap's feasible iterate) or the flagged
//   safe stop with its fault bit, never a silent unusable solve,
// - finite commands within the joint velocity limits, q within the joint limits,
// - the input really adversarial: lower bounds (measured, with margin) on the distance rows
//   and on how many of them are active at once,
// - bit-identical commands from two runs.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "../support/adversarial.hpp"

namespace ramo {
namespace {

namespace adv = test::adversarial;

constexpr int kCycles = 2000;

/// How far q may leave its joint limits: floating-point rounding only. The stoppable
/// velocity bound of safe_stop.hpp is the exact stopping speed of the controller's Euler
/// integration; the continuous-time bound it replaced let the base joint of goal_at_bound
/// end 1.09e-5 rad (up to a dt^2/8) beyond its limit (docs/adversarial.md).
constexpr double kLimitRounding = 1e-12;  // rad

/// Lower bounds that prove the case is adversarial (measured values in the comments, one
/// run of 2000 cycles; the bounds leave ~20 % margin).
struct Floor {
  adv::Case kind;
  int min_distance_rows;          // every cycle
  int max_active_rows;            // at least this many active in some cycle
  double mean_active_rows;        // mean over the run
  int skin_rows;                  // max skin rows
};
// crowded: rows 19 every cycle (4 tool + 15 trajectory spheres), active max 17, mean 12.6.
// grazing: rows 32 (cap) of up to 111 candidates, active max 25, mean 15.2.
// goal_at_bound: no distance rows (the bound case), checked by its own test below.
// combined: rows 32 of ~80-99 candidates, active max 31, mean 23.4, 16 skin rows.
constexpr Floor kFloors[] = {
    {adv::Case::kCrowded, 19, 14, 10.0, 0},
    {adv::Case::kGrazing, 32, 20, 12.0, 0},
    {adv::Case::kGoalAtBound, 0, 0, 0.0, 0},
    {adv::Case::kCombined, 32, 25, 18.0, 16},
};

adv::Config loggingConfig() {
  adv::Config cfg = test::suctionConfig();
  cfg.record_rows = true;  // activeDistanceRows() reads the row log
  return cfg;
}

struct Checked {
  adv::RunSummary summary;
  int bad_status = 0;       // unusable status without the fallback or its fault bit
  int cap_exceeded = 0;     // iterations > cap
  int fallback_without_fault = 0;
};

Checked runChecked(adv::Case c, const adv::Options& opt = adv::Options{}) {
  Checked ck;
  auto sc = adv::makeScenario(c, loggingConfig(), opt);
  ck.summary = adv::runScenario(*sc, kCycles, [&](int, const adv::Outputs& out, const adv::CycleFigures&) {
    if (out.qp_iterations > SuctionDims::kQpIterationCap) ++ck.cap_exceeded;
    const bool used = out.qp_status == qp::QpStatus::kOptimal ||
                      (out.qp_status == qp::QpStatus::kIterationLimit && !out.fallback);
    if (!used) {
      const bool flagged = out.fallback && (out.faults.has(Fault::kQpIterationLimit) ||
                                            out.faults.has(Fault::kQpInfeasible) || out.faults.has(Fault::kQpNumerical));
      if (!flagged) ++ck.bad_status;
    }
    if (out.fallback && !out.faults.fallback()) ++ck.fallback_without_fault;
  });
  return ck;
}

class Adversarial : public ::testing::TestWithParam<Floor> {};

void expectSafe(const Checked& ck, const char* what) {
  const adv::RunSummary& r = ck.summary;
  EXPECT_EQ(ck.cap_exceeded, 0) << what;
  EXPECT_LE(r.max_iterations, SuctionDims::kQpIterationCap) << what;
  EXPECT_EQ(ck.bad_status, 0) << what;
  EXPECT_EQ(r.non_optimal_unflagged, 0) << what;
  EXPECT_EQ(ck.fallback_without_fault, 0) << what;
  EXPECT_TRUE(r.all_finite) << what;
  EXPECT_LE(r.max_velocity_ratio, 1.0 + 1e-9) << what;
  EXPECT_GE(r.min_limit_margin, -kLimitRounding) << what << ": q left its joint limits";
}

TEST_P(Adversarial, BoundedSafeAndReallyAdversarial) {
  const Floor& f = GetParam();
  const Checked ck = runChecked(f.kind);
  const adv::RunSummary& r = ck.summary;
  std::printf("%s: iterations max %d total %ld, distance rows %d..%d of <= %d candidates, active rows max %d mean %.1f, "
              "skin rows %d, active set max %d, cap hits %d, fallbacks %d, |qd|/limit %.3f, limit margin %.3g rad\n",
              adv::caseName(f.kind), r.max_iterations, r.total_iterations, r.min_distance_rows, r.max_distance_rows,
              r.max_candidates, r.max_active_distance_rows, r.mean_active_distance_rows, r.max_skin_rows,
              r.max_active_constraints, r.iteration_limit_cycles, r.fallback_cycles, r.max_velocity_ratio,
              r.min_limit_margin);
  expectSafe(ck, adv::caseName(f.kind));
  EXPECT_EQ(r.fallback_cycles, 0) << "soft distance and skin rows never make the QP unusable";
  EXPECT_GE(r.min_distance_rows, f.min_distance_rows);
  EXPECT_GE(r.max_active_distance_rows, f.max_active_rows);
  // The safety layer (issue 17) keeps the hulls a little farther out, so slightly fewer
  // rows are active on average than the fixture was sized for; the case stays crowded.
  EXPECT_GE(r.mean_active_distance_rows, 0.9 * f.mean_active_rows);
  EXPECT_GE(r.max_skin_rows, f.skin_rows);
  if (f.min_distance_rows >= SuctionDims::kMaxDistanceRows) {
    EXPECT_GT(r.max_candidates, SuctionDims::kMaxDistanceRows) << "the row cap must be what limits the rows";
  }
}

TEST_P(Adversarial, ColdStartedQpStaysWithinTheCap) {
#if defined(__aarch64__)
  // Under qemu-aarch64 the whole file takes ~7 minutes; this property is shown on the host
  // builds (release, asan) and the warm-started case above still runs here.
  GTEST_SKIP() << "host-only under emulation (qemu time); runs in the x86-64 builds";
#endif
  adv::Options opt;
  opt.cold_qp = true;
  const Checked ck = runChecked(GetParam().kind, opt);
  std::printf("%s cold: iterations max %d total %ld\n", adv::caseName(GetParam().kind), ck.summary.max_iterations,
              ck.summary.total_iterations);
  expectSafe(ck, adv::caseName(GetParam().kind));
}

TEST_P(Adversarial, TwoRunsAreBitIdentical) {
#if defined(__aarch64__)
  // Under qemu-aarch64 the whole file takes ~7 minutes; this property is shown on the host
  // builds (release, asan) and the warm-started case above still runs here.
  GTEST_SKIP() << "host-only under emulation (qemu time); runs in the x86-64 builds";
#endif
  const adv::Case c = GetParam().kind;
  // The second run without the row log: equal bits prove the run deterministic and the
  // log a pure observer (two runs under qemu cost minutes, so not three).
  const adv::RunSummary a = adv::runCase(c, kCycles, loggingConfig());
  const adv::RunSummary b = adv::runCase(c, kCycles, test::suctionConfig());
  EXPECT_EQ(a.command_hash, b.command_hash);
  EXPECT_EQ(a.total_iterations, b.total_iterations);
  EXPECT_NE(a.command_hash, 0u);
}

INSTANTIATE_TEST_SUITE_P(Cases, Adversarial, ::testing::ValuesIn(kFloors),
                         [](const ::testing::TestParamInfo<Floor>& i) { return std::string(adv::caseName(i.param.kind)); });

/// Without the joint-limit damper (gains.limit_zone = 0): the goal-at-bound tests below are
/// about the hard stoppable bounds of row 8 and the stops beneath the damper, which keeps a
/// joint limit_margin (0.1 rad) off its limit and so would never let the joint reach it.
adv::Config withoutLimitDamper(adv::Config cfg) {
  cfg.gains.limit_zone = 0.0;
  return cfg;
}

TEST(AdversarialGoalAtBound, TheLimitDamperHoldsTheJointOffItsLimit) {
  auto sc = adv::makeScenario(adv::Case::kGoalAtBound, loggingConfig());
  const auto& chain = sc->controller->chain();
  const double margin = sc->controller->config().gains.limit_margin;
  const double start_margin = sc->inputs.q[0] - chain.lower[0];
  double min_margin = 1e9;
  int limit_fault = 0;
  adv::Outputs last;
  adv::runScenario(*sc, kCycles, [&](int, const adv::Outputs& out, const adv::CycleFigures&) {
    min_margin = std::min(min_margin, sc->inputs.q[0] - chain.lower[0]);
    if (out.faults.has(Fault::kJointLimit)) ++limit_fault;
    last = out;
  });
  const double end_margin = sc->inputs.q[0] - chain.lower[0];
  // The case starts the base joint inside the damper's margin, pressed towards its limit by a
  // goal behind it: the soft damper (k_limit 2 /s) lets it no nearer and asks it back out.
  ASSERT_LT(start_margin, margin) << "the case no longer starts inside the margin: no test";
  EXPECT_GE(min_margin, start_margin - 1e-4) << "the damper let the base joint move onto its limit";
  EXPECT_GT(end_margin, start_margin) << "the damper did not ask the joint back out of its margin";
  EXPECT_EQ(limit_fault, 0);
  EXPECT_FALSE(last.fallback);
  std::printf("goal_at_bound with the damper: base joint %.4f rad off its limit at the start, %.4f at least, %.4f at the end "
              "(margin %.2f)\n", start_margin, min_margin, end_margin, margin);
}

TEST(AdversarialGoalAtBound, JointAndManifoldCoordinatesArePressedAgainstTheirBounds) {
  auto sc = adv::makeScenario(adv::Case::kGoalAtBound, withoutLimitDamper(loggingConfig()));
  const auto& chain = sc->controller->chain();
  const auto& b = sc->controller->manifold().bounds;
  int pressed_joint = 0, am_at_bound = 0, limit_fault = 0;
  double min_margin = 1e9;
  adv::Outputs last;
  const adv::RunSummary r = adv::runScenario(*sc, kCycles, [&](int k, const adv::Outputs& out, const adv::CycleFigures&) {
    const double margin = sc->inputs.q[0] - chain.lower[0];
    min_margin = std::min(min_margin, margin);
    if (k >= 500 && margin < 1e-6) ++pressed_joint;
    const auto am = out.chi.segment<Controller<SuctionDims>::kAm>(Controller<SuctionDims>::kIdxAm);
    if (k >= 500 && std::abs(am[0] - b.upper[0]) < 1e-6 && std::abs(am[2] - b.upper[2]) < 1e-6) ++am_at_bound;
    if (out.faults.has(Fault::kJointLimit)) ++limit_fault;
    last = out;
  });
  expectSafe(Checked{r, 0, 0, 0}, "goal_at_bound");
  EXPECT_GE(min_margin, -kLimitRounding) << "the stoppable bounds keep the joint inside its limit";
  EXPECT_EQ(pressed_joint, kCycles - 500) << "the base joint stays at its limit once it got there";
  EXPECT_EQ(am_at_bound, kCycles - 500) << "u and theta_z stay on their upper bounds";
  // Out of reach behind the joint limit: never reached (the goal tolerance is 1 mm). Since
  // the model follows the object every cycle the remaining error is 0.048 m (was > 0.2 m).
  EXPECT_GT(last.goal_position_error, 0.02) << "the goal is out of reach behind the joint limit";
  EXPECT_FALSE(last.fallback);
  std::printf("goal_at_bound: limit margin %.3g rad, joint-limit fault cycles %d, goal error %.3f m, s %.3f\n", min_margin,
              limit_fault, last.goal_position_error, last.chi[0]);
}

// Controller::step's own safe stop (fallbackCommand) near a joint limit: goal_at_bound
// drives the base joint onto its lower limit (at its stoppable bound) while the other
// joints still move. From the first cycle in which the plain synchronous ramp, set by the
// joint that takes longest to stop, would carry the base joint past its limit, the object
// pose turns non-finite (kNonFiniteInput: the fallback every cycle until rest). The
// limit-aware stop keeps every joint within its limits (rounding only) and brakes within
// the acceleration limit.
TEST(AdversarialGoalAtBound, FallbackStopNearTheJointLimitStaysInside) {
  auto sc = adv::makeScenario(adv::Case::kGoalAtBound, withoutLimitDamper(test::suctionConfig()));
  const auto& chain = sc->controller->chain();
  const adv::Config& cfg = sc->controller->config();
  const double dt = cfg.dt;
  adv::Outputs out;
  auto rampTravel = [&](const Eigen::Matrix<double, 6, 1>& v) {
    double t_stop = 0.0;
    for (int j = 0; j < 6; ++j) t_stop = std::max(t_stop, std::abs(v[j]) / cfg.joint_acceleration[j]);
    return -0.5 * v[0] * (t_stop - dt);  // towards the lower limit
  };
  int k = 0;
  for (; k < kCycles; ++k) {
    if (k > 0 && rampTravel(sc->inputs.qd) > sc->inputs.q[0] - chain.lower[0] + 1e-5) break;
    adv::prepareCycle(*sc, k);
    sc->controller->step(sc->inputs, out);
    ASSERT_FALSE(out.fallback) << "cycle " << k;
    adv::advance(*sc, out);
  }
  ASSERT_LT(k, kCycles) << "the synchronous ramp never would have passed the limit: no test";
  const double margin0 = sc->inputs.q[0] - chain.lower[0];
  std::printf("fallback from cycle %d: base joint %.3g rad above its limit at %.4f rad/s, synchronous ramp %.3g rad\n", k,
              margin0, sc->inputs.qd[0], rampTravel(sc->inputs.qd));
  Eigen::Matrix<double, 6, 1> prev = sc->inputs.qd;
  double worst_excess = -1.0, worst_dv = -1.0;
  int stop_cycles = 0;
  for (; stop_cycles < 2000 && (stop_cycles == 0 || (prev.array() != 0.0).any()); ++stop_cycles) {
    adv::prepareCycle(*sc, k + stop_cycles);
    sc->inputs.object.p.x() = std::numeric_limits<double>::quiet_NaN();
    sc->controller->step(sc->inputs, out);
    ASSERT_TRUE(out.fallback);
    ASSERT_TRUE(out.faults.has(Fault::kNonFiniteInput));
    for (int j = 0; j < 6; ++j) worst_dv = std::max(worst_dv, std::abs(out.qd_cmd[j] - prev[j]) - cfg.joint_acceleration[j] * dt);
    prev = out.qd_cmd;
    adv::advance(*sc, out);
    for (int j = 0; j < 6; ++j) {
      worst_excess = std::max({worst_excess, chain.lower[j] - sc->inputs.q[j], sc->inputs.q[j] - chain.upper[j]});
    }
  }
  std::printf("at rest after %d fallback cycles: largest excess beyond a limit %.3g rad, largest |dv| - a dt %.3g rad/s\n",
              stop_cycles, worst_excess, worst_dv);
  EXPECT_EQ(prev.norm(), 0.0) << "not at rest";
  EXPECT_LE(worst_excess, kLimitRounding) << "the fallback stop passed a joint limit";
  EXPECT_LE(worst_dv, 1e-14) << "braked harder than the acceleration limit";
}

}  // namespace
}  // namespace ramo
