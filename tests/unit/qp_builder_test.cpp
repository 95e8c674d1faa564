// QpBuilder: the eTaSL problem (11)-(13) assembled from soft / hard rows.
#include <gtest/gtest.h>

#include <memory>

#include "ramo/core/qp/qp.hpp"
#include "ramo/core/qp/qp_builder.hpp"

namespace ramo {
namespace {

using qp::BuildStatus;
using qp::kInf;
using qp::RowKind;
using Builder = qp::QpBuilder<40, 64>;
using Problem = qp::QpProblem<40, 64>;

TEST(QpBuilder, AssemblesTheDocumentedProblem) {
  auto p = std::make_unique<Problem>();
  Builder b;
  ASSERT_EQ(b.begin(*p, 2, 1, 0.1), BuildStatus::kOk);
  ASSERT_EQ(b.setBounds(0, -1.5, 1.5), BuildStatus::kOk);
  const Eigen::RowVector3d a_eq(1, 2, 0), a_soft(0, 1, 1), a_heq(1, 0, 0), a_hin(0, 0, 1);
  ASSERT_EQ(b.addSoftEquality(a_eq, 3.0, 2.0), BuildStatus::kOk);
  EXPECT_EQ(b.rows(), 0);  // soft equalities have no row
  ASSERT_EQ(b.addSoftInequality(a_soft, -1.0, 1.0, 5.0), BuildStatus::kOk);
  ASSERT_EQ(b.addHardEquality(a_heq, 0.5), BuildStatus::kOk);
  ASSERT_EQ(b.addHardInequality(a_hin, -kInf, 2.0), BuildStatus::kOk);
  ASSERT_EQ(b.addHardInequality(a_hin, -kInf, kInf), BuildStatus::kOk);  // no bound: ignored
  ASSERT_EQ(b.finish(), BuildStatus::kOk);
  EXPECT_EQ(p->n, 4);
  EXPECT_EQ(p->m, 3);
  EXPECT_EQ(p->dense, 3);
  EXPECT_EQ(b.slacks(), 1);
  EXPECT_EQ(b.slackRow(0), 0);
  EXPECT_EQ(b.softEqualities(), 1);
  Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
  H.topLeftCorner(3, 3) = 0.1 * Eigen::Matrix3d::Identity() + 2.0 * a_eq.transpose() * a_eq;
  H(3, 3) = 5.0;
  EXPECT_LE((p->H.topLeftCorner(4, 4) - H).norm(), 1e-15);
  Eigen::Vector4d g = Eigen::Vector4d::Zero();
  g.head(3) = -2.0 * 3.0 * a_eq.transpose();
  EXPECT_LE((p->g.head(4) - g).norm(), 1e-15);
  Eigen::Matrix<double, 3, 4> A;
  A << 0, 1, 1, -1,  // a v - eps
      1, 0, 0, 0,    //
      0, 0, 1, 0;
  EXPECT_LE((p->A.topLeftCorner(3, 4) - A).norm(), 0.0);
  EXPECT_EQ(p->lbA[0], -1.0);
  EXPECT_EQ(p->ubA[0], 1.0);
  EXPECT_EQ(p->lbA[1], 0.5);
  EXPECT_EQ(p->ubA[1], 0.5);
  EXPECT_EQ(p->lbA[2], -kInf);
  EXPECT_EQ(p->lb[0], -1.5);
  EXPECT_EQ(p->ub[0], 1.5);
  EXPECT_EQ(p->lb[3], -kInf);
  EXPECT_EQ(p->ub[3], kInf);
}

TEST(QpBuilder, SlackSignConventionAndWeights) {
  // min 1/2 (v - 2)^2 + 1/2 w eps^2 + mu/2 v^2  s.t.  v - eps <= 1.
  auto p = std::make_unique<Problem>();
  auto s = std::make_unique<qp::QpSolver<40, 64>>();
  qp::QpSolution<40, 64> x;
  Builder b;
  for (double w : {1.0, 4.0}) {
    const double mu = 1e-3;
    ASSERT_EQ(b.begin(*p, 1, 0, mu), BuildStatus::kOk);
    const Eigen::Matrix<double, 1, 1> one = Eigen::Matrix<double, 1, 1>::Ones();
    ASSERT_EQ(b.addSoftEquality(one, 2.0, 1.0), BuildStatus::kOk);
    ASSERT_EQ(b.addSoftInequality(one, -kInf, 1.0, w), BuildStatus::kOk);
    ASSERT_EQ(b.finish(), BuildStatus::kOk);
    ASSERT_EQ(s->solve(*p, x), qp::QpStatus::kOptimal);
    // Stationarity: (v - 2) + mu v + w (v - 1) = 0; eps = v - 1 > 0 (above the upper bound).
    const double v = (2.0 + w) / (1.0 + w + mu);
    EXPECT_NEAR(x.x[0], v, 1e-13);
    EXPECT_NEAR(x.x[1], v - 1.0, 1e-13);
    EXPECT_GT(x.x[1], 0.0);
  }
  // Hard instead of soft: the bound holds exactly.
  ASSERT_EQ(b.begin(*p, 1, 0, 1e-3), BuildStatus::kOk);
  ASSERT_EQ(b.addSoftEquality(Eigen::Matrix<double, 1, 1>::Ones(), 2.0, 1.0), BuildStatus::kOk);
  ASSERT_EQ(b.addHardInequality(Eigen::Matrix<double, 1, 1>::Ones(), -kInf, 1.0), BuildStatus::kOk);
  ASSERT_EQ(b.finish(), BuildStatus::kOk);
  ASSERT_EQ(s->solve(*p, x), qp::QpStatus::kOptimal);
  EXPECT_NEAR(x.x[0], 1.0, 1e-14);
}

TEST(QpBuilder, AcceptsExpressionsAndStridedRows) {
  auto p = std::make_unique<Problem>();
  Builder b;
  ASSERT_EQ(b.begin(*p, 3, 0, 1e-2), BuildStatus::kOk);
  Eigen::Matrix3d J;  // column-major: a row is strided
  J << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  ASSERT_EQ(b.addHardInequality(J.row(1), 0.0, 1.0), BuildStatus::kOk);
  ASSERT_EQ(b.addHardInequality(2.0 * J.row(2), 0.0, 1.0), BuildStatus::kOk);
  ASSERT_EQ(b.finish(), BuildStatus::kOk);
  EXPECT_EQ(p->A(0, 1), 5.0);
  EXPECT_EQ(p->A(1, 2), 18.0);
}

TEST(QpBuilder, RefusesBadRowsAndFullCapacity) {
  auto p = std::make_unique<Problem>();
  Builder b;
  const Eigen::RowVector2d a(1, 1);
  EXPECT_EQ(b.addHardInequality(a, 0, 1), BuildStatus::kNotStarted);
  EXPECT_EQ(b.begin(*p, 30, 11, 1e-3), BuildStatus::kCapacityExceeded);
  EXPECT_EQ(b.begin(*p, 1, 1, 0.0), BuildStatus::kInvalidRow);  // mu must be > 0
  ASSERT_EQ(b.begin(*p, 1, 1, 1e-3), BuildStatus::kOk);
  EXPECT_EQ(b.addHardInequality(Eigen::RowVector3d(1, 1, 1), 0, 1), BuildStatus::kInvalidRow);  // length
  EXPECT_EQ(b.addHardInequality(Eigen::RowVector2d(1, std::nan("")), 0, 1), BuildStatus::kInvalidRow);
  EXPECT_EQ(b.addHardInequality(a, 1, 0), BuildStatus::kInvalidRow);
  EXPECT_EQ(b.addSoftInequality(a, 0, 1, 0.0), BuildStatus::kInvalidRow);
  EXPECT_EQ(b.addSoftEquality(a, kInf, 1.0), BuildStatus::kInvalidRow);
  EXPECT_EQ(b.setBounds(2, -1, 1), BuildStatus::kInvalidRow);
  EXPECT_EQ(b.rows(), 0);
  for (int i = 0; i < 38; ++i) ASSERT_EQ(b.addSoftInequality(a, 0, 1, 1.0), BuildStatus::kOk) << i;
  EXPECT_EQ(b.addSoftInequality(a, 0, 1, 1.0), BuildStatus::kCapacityExceeded);  // 2 + 38 = 40 variables
  for (int i = 38; i < 64; ++i) ASSERT_EQ(b.addHardInequality(a, 0, 1), BuildStatus::kOk) << i;
  EXPECT_EQ(b.addHardInequality(a, 0, 1), BuildStatus::kCapacityExceeded);  // 64 rows
  EXPECT_EQ(b.addSoftEquality(a, 0.0, 1.0), BuildStatus::kOk);             // needs no row
  ASSERT_EQ(b.finish(), BuildStatus::kOk);
  EXPECT_EQ(p->n, 40);
  EXPECT_EQ(p->m, 64);
}

}  // namespace
}  // namespace ramo
