#pragma once
// Crack nucleation and propagation at a pitched vertex (paper §2.2, Fig. 2).
//
// Convention: a plane through V is given by the angle theta in [0, pi) of its
// unit normal n = (cos theta, sin theta); its tangent is t = (-sin theta,
// cos theta). On a plane in intact material the bonded traction is just
// s_B = sigma n, with local components (n . sigma n, t . sigma n), and the
// effective stress is (8) of it. A crack opens under the normal traction of
// the plane, so the crack *runs along the plane*: the requested crack
// direction is the line of angle theta + pi/2 (mod pi).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sdgfrac/fracture/damage.hpp"
#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::fracture {

/// Unit normal of the plane of normal angle theta.
Eigen::Vector2d plane_normal(double theta);

/// Bonded traction of intact material on the plane theta, local frame (n, t).
Eigen::Vector2d plane_traction(const Eigen::Matrix2d& stress, double theta);

/// Effective stress s(theta), eq. (8), on the plane of normal angle theta.
double plane_effective_stress(const Eigen::Matrix2d& stress, double theta, const ShearCriterion& criterion);

/// One local maximum of s(theta) over plane orientations.
struct EffectiveStressMaximum {
  double normal_angle = 0;      ///< theta of the plane, [0, pi)
  double crack_angle = 0;       ///< direction of the crack line, theta + pi/2 mod pi, [0, pi)
  double effective_stress = 0;  ///< s at the maximum [Pa]
  double plateau_width = 0;     ///< > 0 when the maximum is flat over an interval (its middle is taken)
};

/// All local maxima of s(theta) over theta in [0, pi) (periodic). Robust:
/// `samples` equally spaced values, flat runs (within a relative 1e-9)
/// grouped into plateaus whose middle is taken, isolated maxima refined by
/// golden-section search between their sampled neighbours. Returns nothing
/// when s vanishes everywhere; one maximum at theta = 0 with plateau_width pi
/// when s is the same on every plane (isotropic tension).
std::vector<EffectiveStressMaximum> effective_stress_maxima(const Eigen::Matrix2d& stress,
                                                            const ShearCriterion& criterion, int samples = 360);

/// An upper bound of s(theta) over all planes: the smaller of max(1, beta_s)
/// max |principal stress| (|sigma n| <= max |lambda_i|) and
/// sqrt(max(lambda_1, 0)^2 + beta_s^2 R^2) (R: Mohr-circle radius). Below
/// s_bar no plane can nucleate. The frictional drive is never above the
/// paper's, so the bound holds for both.
double effective_stress_bound(const Eigen::Matrix2d& stress, const ShearCriterion& criterion);

/// The crack requests at a vertex: the local maxima that exceed the vertex
/// strength s_bar (V is then an active crack tip); several give branching.
/// Returns at once when effective_stress_bound is below s_bar.
std::vector<EffectiveStressMaximum> crack_requests(const Eigen::Matrix2d& stress, const ShearCriterion& criterion,
                                                   double strength, int samples = 360);

/// Angle between two undirected lines of angles a and b, in [0, pi/2].
double line_misalignment(double a, double b);

/// The mesh edge chosen for a requested crack.
struct EdgeChoice {
  int edge = -1;
  int far_vertex = -1;        ///< the edge's other end
  double misalignment = 0.0;  ///< angle between the edge and the requested direction [rad]
};

/// The edge of vertex V best aligned with the requested crack line of angle
/// `crack_angle` (either way along the line), among the interior edges of V
/// not excluded (excluded[e] true: already cracked). When `away_from` is a
/// direction (unit vector), only edges making an angle below pi/2 with it
/// count: a tip grows forward. nullopt when no edge qualifies.
std::optional<EdgeChoice> best_aligned_edge(const mesh::Mesh& mesh, int vertex, double crack_angle,
                                            const std::vector<bool>& excluded,
                                            const std::optional<Eigen::Vector2d>& away_from = std::nullopt);

/// Vertices that are crack-tip candidates before any crack has grown: the
/// perforation tips (Mesh::perforation_tips).
std::vector<int> initial_crack_tips(const mesh::Mesh& mesh);

}  // namespace sdgfrac::fracture
