#pragma once
// Riemann target values of a crack interface per contact mode (paper §2.1.1)
// and the macroscopic targets (5). Local frame of the edge: component 0 along
// the normal n (from side + to side -), component 1 along the tangent.
// The bonded / contact-stick (3) and separation (4) solutions are those of
// sdg::bonded_target and sdg::separation_target; this file adds contact-slip
// with Coulomb friction, the choice of the debonded mode and the blend (5).
//
// Characteristics (docs/design.md, "Formulation", consistent with (4b)): per component i,
//   s*^i = s^{i+} + Z^{i+} (v*^{i+} - v^{i+})   (carried from side +)
//   s*^i = s^{i-} - Z^{i-} (v*^{i-} - v^{i-})   (carried from side -)
// The jump rate of delta = u- - u+ is w = v*- - v*+, and the power the
// interface takes from the bulk per unit length is s* . w (docs/fracture.md).
#include <Eigen/Core>

#include "sdgfrac/sdg/affine_target.hpp"
#include "sdgfrac/sdg/riemann.hpp"

namespace sdgfrac::fracture {

using sdg::RiemannSide;
using sdg::RiemannTarget;

enum class ContactMode { bonded, separation, contact_stick, contact_slip };

const char* to_string(ContactMode mode);

/// Target velocities for a given target traction s* from the characteristics
/// of each side: v*+ = v+ + (s* - s+)/Z+, v*- = v- - (s* - s-)/Z-.
RiemannTarget target_for_traction(const RiemannSide& plus, const RiemannSide& minus, const Eigen::Vector2d& traction);

/// Contact with Coulomb friction (coefficient mu_f): the normal components are
/// bonded (3) (no interpenetration, common normal velocity); the tangential
/// traction is the stick (bonded) one s_ST^2 when it lies inside the cone
/// |s^2 - S^2| <= mu_f |s^1 - S^1|, else it is limited to the cone's edge,
/// S^2 + mu_f |s^1 - S^1| sign(s_ST^2 - S^2), and the sides slip. S is the
/// traction the faces carry when open (S = (-p, 0) in a pressurised crack,
/// 0 in a dry one), so s^1 - S^1 <= 0 is the solid-on-solid contact pressure.
/// The slip rate w^2 = v*^{2-} - v*^{2+} = (s_ST^2 - s*^2)(1/Z^{2+} + 1/Z^{2-})
/// then has the sign of the friction traction: friction dissipates.
RiemannTarget contact_target(const RiemannSide& plus, const RiemannSide& minus, const Eigen::Vector2d& open_traction,
                             double friction, ContactMode* mode = nullptr);

/// True when the faces of a debonded interface would open under the open-face
/// traction S: the bonded normal traction is more tensile than S^1, which is
/// the same as a positive normal jump rate of the separation solution (4),
/// w^1 = (s_B^1 - S^1)(1/Z^{1+} + 1/Z^{1-}).
bool faces_open(const RiemannTarget& bonded, const Eigen::Vector2d& open_traction);

/// Debonded solution s_D, v_D±: separation (4) with S when the faces would
/// open, contact (stick or slip) when they would interpenetrate. `opening` is
/// the normal jump delta^1 already there: while it is positive the faces are
/// apart and cannot touch, so the solution is separation whatever the traction
/// (contact needs a closed gap).
RiemannTarget debonded_target(const RiemannSide& plus, const RiemannSide& minus, const Eigen::Vector2d& open_traction,
                              double friction, ContactMode* mode = nullptr, double opening = 0.0);

/// Macroscopic targets, eq. (5): s* = (1-D) s_B + D s_D, v*± = (1-D) v_B + D v_D±.
RiemannTarget blend_targets(const RiemannTarget& bonded, const RiemannTarget& debonded, double damage);

/// Everything one interface point needs, from the traces: bonded (3),
/// debonded and macroscopic (5) targets, and the debonded mode.
struct InterfaceTargets {
  RiemannTarget bonded;
  RiemannTarget debonded;
  RiemannTarget macroscopic;
  ContactMode debonded_mode = ContactMode::separation;
  Eigen::Vector2d open_traction = Eigen::Vector2d::Zero();  ///< S the open faces carry
  Eigen::Vector2d jump_rate() const { return macroscopic.velocity_minus - macroscopic.velocity_plus; }
};

InterfaceTargets interface_targets(const RiemannSide& plus, const RiemannSide& minus, double damage,
                                   const Eigen::Vector2d& open_traction, double friction, double opening = 0.0);

/// The debonded mode the traces select (separation / stick / slip) and, for
/// slip, the direction +-1 of the friction traction (the sign of s_ST^2 - S^2).
struct DebondedMode {
  ContactMode mode = ContactMode::separation;
  double slip_direction = 0.0;
};
DebondedMode select_debonded_mode(const RiemannSide& plus, const RiemannSide& minus,
                                  const Eigen::Vector2d& open_traction, double friction, double opening = 0.0);

/// Debonded solution in a given (lagged) mode. For a fixed mode it is an
/// AFFINE function of the traces, as the tent kernel's EdgeTargetModel
/// contract requires: separation (4); stick = bonded (3); slip: normal bonded,
/// tangential S^2 + mu_f (S^1 - s_B^1) * slip_direction (the cone edge, with
/// the contact pressure S^1 - s_B^1 taken with its sign, so no |.|).
RiemannTarget debonded_target_in_mode(const RiemannSide& plus, const RiemannSide& minus,
                                      const Eigen::Vector2d& open_traction, double friction, const DebondedMode& mode);

/// interface_targets with the debonded mode held fixed (affine in the traces).
InterfaceTargets interface_targets_in_mode(const RiemannSide& plus, const RiemannSide& minus, double damage,
                                           const Eigen::Vector2d& open_traction, double friction,
                                           const DebondedMode& mode);

/// How far the macroscopic traction target (5) of an interface point moves
/// when its debonded mode changes from `from` to `to` at the same traces:
/// |s*_to - s*_from| = D |s_D,to - s_D,from|. By the characteristics each
/// side's velocity target moves by that over its impedance. The Coulomb
/// contact law is continuous in the traces at its mode boundaries
/// (separation to slip at zero contact pressure, slip to stick at the cone's
/// edge), so a point that only crosses a boundary moves little; a gap that
/// closes under pressure, or a crack that opens under shear, moves by the
/// jump of the law.
double mode_change_traction(const RiemannSide& plus, const RiemannSide& minus, double damage,
                            const Eigen::Vector2d& open_traction, double friction, const DebondedMode& from,
                            const DebondedMode& to);

/// The affine map of debonded_target_in_mode (closed form: affine_target.hpp
/// for separation and stick, the cone edge for slip).
sdg::AffineTarget debonded_affine_in_mode(const Eigen::Vector2d& z_plus, const Eigen::Vector2d& z_minus,
                                          const Eigen::Vector2d& open_traction, double friction,
                                          const DebondedMode& mode);

/// The affine map of interface_targets_in_mode(...).macroscopic, eq. (5):
/// (1 - D) bonded + D debonded, in closed form (one evaluation per point
/// instead of probing).
sdg::AffineTarget interface_affine_in_mode(const Eigen::Vector2d& z_plus, const Eigen::Vector2d& z_minus, double damage,
                                           const Eigen::Vector2d& open_traction, double friction,
                                           const DebondedMode& mode);

}  // namespace sdgfrac::fracture
