#include "ramo/core/manifold/normal_frame.hpp"

#include <cmath>

namespace ramo::manifold {

namespace {

/// x = e - (e.z) z and its derivative along dz, for a fixed vector e.
Vec3 projectedDerivative(const Vec3& e, const Vec3& z, const Vec3& dz) { return -(e.dot(dz) * z + e.dot(z) * dz); }

/// d/dt of x/|x| given dx.
Vec3 normalizedDerivative(const Vec3& x_unit, double norm, const Vec3& dx) {
  return (dx - x_unit * x_unit.dot(dx)) / norm;
}

}  // namespace

ManifoldStatus normalFrame(const SurfacePoint& p, const Mat3& R0_obj, NormalFrame& out) {
  out = NormalFrame{};
  if (!(p.g.allFinite() && p.gu.allFinite() && p.gv.allFinite() && p.guu.allFinite() && p.guv.allFinite() &&
        p.gvv.allFinite() && R0_obj.allFinite())) {
    return ManifoldStatus::kNonFinite;
  }
  ManifoldStatus status = ManifoldStatus::kOk;
  const Vec3 x0 = R0_obj.col(0);
  const Vec3 z0 = R0_obj.col(2);

  // eq. (7) and its derivatives: d(-c/|c|) = -(I - z z^T) dc / |c|.
  const Vec3 c = p.gu.cross(p.gv);
  const double cn = c.norm();
  Vec3 z, dzu, dzv;
  if (!(cn > kSingularCrossNorm)) {
    z = z0;
    dzu.setZero();
    dzv.setZero();
    status = ManifoldStatus::kSingularSurface;
  } else {
    z = -c / cn;
    const Vec3 cu = p.guu.cross(p.gv) + p.gu.cross(p.guv);
    const Vec3 cv = p.guv.cross(p.gv) + p.gu.cross(p.gvv);
    dzu = -(cu - z * z.dot(cu)) / cn;
    dzv = -(cv - z * z.dot(cv)) / cn;
  }

  // eq. (8): a = x0 projected onto the tangent plane.
  const Vec3 a = x0 - x0.dot(z) * z;
  const Vec3 dau = projectedDerivative(x0, z, dzu);
  const Vec3 dav = projectedDerivative(x0, z, dzv);
  const double s = a.norm();

  Vec3 xr = a, dxru = dau, dxrv = dav;
  double w = 1.0;
  if (s < kBlendHigh) {
    const double t = (s - kBlendLow) / (kBlendHigh - kBlendLow);
    double dw_ds = 0.0;
    if (t <= 0.0) {
      w = 0.0;
    } else {
      w = t * t * (3.0 - 2.0 * t);
      dw_ds = 6.0 * t * (1.0 - t) / (kBlendHigh - kBlendLow);
    }
    // Minimal-rotation fallback b = Rmin(z0 -> z) x0 = x0 + k x x0 + k x (k x x0) / (1 + c0),
    // k = z0 x z, c0 = z0 . z. In the band |c0| <= kBlendHigh, so 1 + c0 >= 0.5.
    const double c0 = z0.dot(z);
    const double inv = 1.0 / (1.0 + c0);
    const Vec3 k = z0.cross(z);
    const Vec3 kx = k.cross(x0);
    const Vec3 kkx = k.cross(kx);
    const Vec3 b = x0 + kx + kkx * inv;
    auto db = [&](const Vec3& dz) {
      const Vec3 dk = z0.cross(dz);
      const double dc = z0.dot(dz);
      const Vec3 dkx = dk.cross(x0);
      const Vec3 dkkx = dk.cross(kx) + k.cross(dkx);
      return Vec3(dkx + dkkx * inv - kkx * (dc * inv * inv));
    };
    const double dsu = s > 0.0 ? a.dot(dau) / s : 0.0;
    const double dsv = s > 0.0 ? a.dot(dav) / s : 0.0;
    xr = w * a + (1.0 - w) * b;
    dxru = (dw_ds * dsu) * (a - b) + w * dau + (1.0 - w) * db(dzu);
    dxrv = (dw_ds * dsv) * (a - b) + w * dav + (1.0 - w) * db(dzv);
  }
  out.eq8_weight = w;

  double xn = xr.norm();
  if (!(xn > 1e-9)) {
    // Only reachable for normals facing away from the tool inside the blend band.
    int k = 0;
    z.cwiseAbs().minCoeff(&k);
    const Vec3 e = Vec3::Unit(k);
    xr = e - e.dot(z) * z;
    dxru = projectedDerivative(e, z, dzu);
    dxrv = projectedDerivative(e, z, dzv);
    xn = xr.norm();
    if (status == ManifoldStatus::kOk) status = ManifoldStatus::kDegenerateFrame;
  }
  Vec3 x = xr / xn;
  const Vec3 dxu = normalizedDerivative(x, xn, dxru);
  const Vec3 dxv = normalizedDerivative(x, xn, dxrv);
  x = (x - x.dot(z) * z).normalized();  // round-off only
  const Vec3 y = z.cross(x);
  const Vec3 dyu = dzu.cross(x) + z.cross(dxu);
  const Vec3 dyv = dzv.cross(x) + z.cross(dxv);

  out.R.col(0) = x;
  out.R.col(1) = y;
  out.R.col(2) = z;
  out.dz_du = dzu;
  out.dz_dv = dzv;
  // For an orthonormal R, dR = [w]x R gives w = 1/2 sum_i r_i x dr_i.
  out.omega_u = 0.5 * (x.cross(dxu) + y.cross(dyu) + z.cross(dzu));
  out.omega_v = 0.5 * (x.cross(dxv) + y.cross(dyv) + z.cross(dzv));
  return status;
}

}  // namespace ramo::manifold
