#pragma once
// Definitions of QpBuilder<NMax, MMax>; include in one .cpp per capacity and instantiate
// there (qp_builder.cpp does <40,64> and <64,128>).
#include <cmath>

#include "ramo/core/qp/qp_builder.hpp"

namespace ramo::qp {

template <int NMax, int MMax>
BuildStatus QpBuilder<NMax, MMax>::begin(Problem& p, int nq, int nchi, double mu) {
  p_ = nullptr;
  if (nq < 0 || nchi < 0 || nq + nchi > NMax) return BuildStatus::kCapacityExceeded;
  if (!(mu > 0.0) || !std::isfinite(mu)) return BuildStatus::kInvalidRow;
  p_ = &p;
  nv_ = nq + nchi;
  ns_ = 0;
  m_ = 0;
  n_soft_eq_ = 0;
  mu_ = mu;
  p.n = nv_;
  p.m = 0;
  p.dense = nv_;
  p.H.topLeftCorner(nv_, nv_).setZero();
  p.H.topLeftCorner(nv_, nv_).diagonal().setConstant(mu);
  p.g.head(nv_).setZero();
  p.lb.head(nv_).setConstant(-kInf);
  p.ub.head(nv_).setConstant(kInf);
  return BuildStatus::kOk;
}

template <int NMax, int MMax>
BuildStatus QpBuilder<NMax, MMax>::setBounds(int var, double lower, double upper) {
  if (p_ == nullptr) return BuildStatus::kNotStarted;
  if (var < 0 || var >= nv_ || std::isnan(lower) || std::isnan(upper) || lower > upper || lower == kInf ||
      upper == -kInf)
    return BuildStatus::kInvalidRow;
  p_->lb[var] = lower;
  p_->ub[var] = upper;
  return BuildStatus::kOk;
}

template <int NMax, int MMax>
BuildStatus QpBuilder<NMax, MMax>::commitRow(double lower, double upper, double weight, RowKind kind) {
  Problem& p = *p_;
  const int nv = nv_;
  if (!row_.head(nv).allFinite() || std::isnan(lower) || std::isnan(upper) || lower > upper || lower == kInf ||
      upper == -kInf)
    return BuildStatus::kInvalidRow;
  if (lower == -kInf && upper == kInf) return BuildStatus::kOk;  // no bound: nothing to add
  if (kind == RowKind::kSoft && (!(weight > 0.0) || !std::isfinite(weight))) return BuildStatus::kInvalidRow;
  if (kind == RowKind::kSoft && lower == upper) {
    // w/2 (a v - r)^2: H += w a'a (lower triangle), g -= w r a'.
    auto Hd = p.H.topLeftCorner(nv, nv);
    Hd.template selfadjointView<Eigen::Lower>().rankUpdate(row_.head(nv).transpose(), weight);
    p.g.head(nv) -= (weight * lower) * row_.head(nv).transpose();
    ++n_soft_eq_;
    return BuildStatus::kOk;
  }
  if (m_ >= MMax) return BuildStatus::kCapacityExceeded;
  if (kind == RowKind::kSoft && nv + ns_ >= NMax) return BuildStatus::kCapacityExceeded;
  const int i = m_;
  p.A.row(i).head(nv) = row_.head(nv);
  p.lbA[i] = lower;
  p.ubA[i] = upper;
  if (kind == RowKind::kSoft) {
    slack_weight_[ns_] = weight;
    slack_row_[ns_] = i;
    ++ns_;
  }
  ++m_;
  return BuildStatus::kOk;
}

template <int NMax, int MMax>
BuildStatus QpBuilder<NMax, MMax>::finish() {
  if (p_ == nullptr) return BuildStatus::kNotStarted;
  Problem& p = *p_;
  const int nv = nv_;
  const int ns = ns_;
  const int n = nv + ns;
  // Mirror the lower triangle of the dense block (the solver reads only the lower one).
  for (int j = 1; j < nv; ++j) p.H.col(j).head(j) = p.H.row(j).head(j).transpose();
  if (ns > 0) {
    p.H.block(0, nv, nv, ns).setZero();
    p.H.block(nv, 0, ns, n).setZero();
    p.H.diagonal().segment(nv, ns) = slack_weight_.head(ns);
    p.g.segment(nv, ns).setZero();
    p.lb.segment(nv, ns).setConstant(-kInf);
    p.ub.segment(nv, ns).setConstant(kInf);
    p.A.block(0, nv, m_, ns).setZero();
    for (int k = 0; k < ns; ++k) p.A(slack_row_[k], nv + k) = -1.0;  // a v - eps_k, eq. (12)
  }
  p.n = n;
  p.m = m_;
  p.dense = nv;
  return BuildStatus::kOk;
}

}  // namespace ramo::qp
