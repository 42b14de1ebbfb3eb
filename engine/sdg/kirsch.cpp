// Kirsch and Lame fields around a circular hole (formulas in kirsch.hpp).
#include "sdgfrac/sdg/kirsch.hpp"

#include <cmath>

namespace sdgfrac::sdg {
namespace {

State from_polar(double srr, double stt, double srt, const mesh::Point& x) {
  const double th = std::atan2(x.y(), x.x());
  const double c = std::cos(th), s = std::sin(th);
  State q = State::Zero();
  q[0] = srr * c * c + stt * s * s - 2 * srt * s * c;
  q[1] = srr * s * s + stt * c * c + 2 * srt * s * c;
  q[2] = (srr - stt) * s * c + srt * (c * c - s * s);
  return q;
}

}  // namespace

State kirsch_state(const InSituStress& in_situ, double a, const mesh::Point& x) {
  const double s1 = -in_situ.sigma_H(), s2 = -in_situ.sigma_h;
  const double P = 0.5 * (s1 + s2), Q = 0.5 * (s1 - s2);
  const double r2 = x.squaredNorm(), a2 = a * a / r2, a4 = a2 * a2;
  const double th = std::atan2(x.y(), x.x());
  const double c2 = std::cos(2 * th), sn2 = std::sin(2 * th);
  const double srr = P * (1 - a2) + Q * (1 - 4 * a2 + 3 * a4) * c2;
  const double stt = P * (1 + a2) - Q * (1 + 3 * a4) * c2;
  const double srt = -Q * (1 + 2 * a2 - 3 * a4) * sn2;
  return from_polar(srr, stt, srt, x);
}

State lame_pressure_state(double p, double a, const mesh::Point& x) {
  const double a2 = a * a / x.squaredNorm();
  return from_polar(-p * a2, p * a2, 0.0, x);
}

Eigen::Vector3d polar_stress(const State& q, const mesh::Point& x) {
  const double th = std::atan2(x.y(), x.x());
  const double c = std::cos(th), s = std::sin(th);
  const double srr = q[0] * c * c + q[1] * s * s + 2 * q[2] * s * c;
  const double stt = q[0] * s * s + q[1] * c * c - 2 * q[2] * s * c;
  const double srt = (q[1] - q[0]) * s * c + q[2] * (c * c - s * s);
  return {srr, stt, srt};
}

}  // namespace sdgfrac::sdg
