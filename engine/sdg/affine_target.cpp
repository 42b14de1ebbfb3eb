// Riemann targets as affine maps of the traces (see affine_target.hpp).
#include "sdgfrac/sdg/affine_target.hpp"

namespace sdgfrac::sdg {

namespace {
Eigen::Matrix<double, 8, 1> stacked(const RiemannSide& plus, const RiemannSide& minus) {
  Eigen::Matrix<double, 8, 1> x;
  x << plus.traction, plus.velocity, minus.traction, minus.velocity;
  return x;
}
}  // namespace

RiemannTarget AffineTarget::apply(const RiemannSide& plus, const RiemannSide& minus) const {
  const Eigen::Matrix<double, 6, 1> y = jacobian * stacked(plus, minus) + offset;
  return {y.segment<2>(row_traction), y.segment<2>(row_velocity_plus), y.segment<2>(row_velocity_minus)};
}

AffineTarget bonded_affine(const Eigen::Vector2d& z_plus, const Eigen::Vector2d& z_minus) {
  AffineTarget a;
  auto& J = a.jacobian;
  for (int i = 0; i < 2; ++i) {
    const double zp = z_plus[i], zm = z_minus[i], sum = zp + zm;
    // s* = (Z- s+ + Z+ s-)/(Z+ + Z-) + Z+ Z- (v- - v+)/(Z+ + Z-), eq. (3a)
    J(row_traction + i, col_traction_plus + i) = zm / sum;
    J(row_traction + i, col_traction_minus + i) = zp / sum;
    J(row_traction + i, col_velocity_plus + i) = -zp * zm / sum;
    J(row_traction + i, col_velocity_minus + i) = zp * zm / sum;
    // v* = (s- - s+)/(Z+ + Z-) + (Z+ v+ + Z- v-)/(Z+ + Z-), eq. (3b), seen by both sides
    for (int row : {row_velocity_plus, row_velocity_minus}) {
      J(row + i, col_traction_plus + i) = -1.0 / sum;
      J(row + i, col_traction_minus + i) = 1.0 / sum;
      J(row + i, col_velocity_plus + i) = zp / sum;
      J(row + i, col_velocity_minus + i) = zm / sum;
    }
  }
  return a;
}

AffineTarget separation_affine(const Eigen::Vector2d& z_plus, const Eigen::Vector2d& z_minus,
                               const Eigen::Vector2d& prescribed_traction) {
  AffineTarget a;
  auto& J = a.jacobian;
  for (int i = 0; i < 2; ++i) {
    const double S = prescribed_traction[i];
    a.offset[row_traction + i] = S;  // s* = S, eq. (4a)
    // v*+ = v+ + (S - s+)/Z+, v*- = v- - (S - s-)/Z-, eq. (4b)
    J(row_velocity_plus + i, col_velocity_plus + i) = 1.0;
    J(row_velocity_plus + i, col_traction_plus + i) = -1.0 / z_plus[i];
    a.offset[row_velocity_plus + i] = S / z_plus[i];
    J(row_velocity_minus + i, col_velocity_minus + i) = 1.0;
    J(row_velocity_minus + i, col_traction_minus + i) = 1.0 / z_minus[i];
    a.offset[row_velocity_minus + i] = -S / z_minus[i];
  }
  return a;
}

AffineTarget blend_affine(const AffineTarget& a, const AffineTarget& b, double w) {
  AffineTarget out;
  out.jacobian = (1.0 - w) * a.jacobian + w * b.jacobian;
  out.offset = (1.0 - w) * a.offset + w * b.offset;
  return out;
}

AffineTarget probe_affine(const std::function<RiemannTarget(const RiemannSide&, const RiemannSide&)>& target,
                          const Eigen::Vector2d& impedance) {
  auto evaluate = [&](const Eigen::Matrix<double, 8, 1>& x) {
    const RiemannSide plus{x.segment<2>(0), x.segment<2>(2), impedance};
    const RiemannSide minus{x.segment<2>(4), x.segment<2>(6), impedance};
    const RiemannTarget t = target(plus, minus);
    Eigen::Matrix<double, 6, 1> y;
    y << t.traction, t.velocity_plus, t.velocity_minus;
    return y;
  };
  AffineTarget a;
  a.offset = evaluate(Eigen::Matrix<double, 8, 1>::Zero());
  for (int c = 0; c < 8; ++c) {
    const bool stress = (c % 4) < 2;
    const double amp = stress ? impedance[0] : 1.0;  // a stress probe of Z x (1 m/s)
    Eigen::Matrix<double, 8, 1> x = Eigen::Matrix<double, 8, 1>::Zero();
    x[c] = amp;
    a.jacobian.col(c) = (evaluate(x) - a.offset) / amp;
  }
  return a;
}

}  // namespace sdgfrac::sdg
