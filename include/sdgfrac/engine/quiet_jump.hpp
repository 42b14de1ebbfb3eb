#pragma once
// Quiet-stretch jump (docs/quiet-jump.md): a
// slowly loaded realisation grows in clusters of events separated by long
// quiet stretches in which the rock sits on the steady ramp of its current
// crack network. There the state moves at constant rates: the stress and
// the interface jumps grow linearly with the load, the velocity is the
// ramp's constant one, partly damaged crack edges creep. The jump measures
// those rates from the run itself: least-squares slopes over the flat fronts
// (every `interval`) of a window at least `window` long that starts `settle`
// after the last event (a growth, an edge becoming fully damaged, a crack
// point changing its debonded mode by more than a tolerance, a jump's
// landing). It predicts from them the next event: growth (rule (8) at every
// vertex, CrackGrowth::would_grow, on the extrapolated vertex stresses) or a
// change of the debonded mode of a crack point larger than the tolerance (a
// face opening, closing, starting or stopping to slide: select_debonded_mode
// on the extrapolated traces and opening), on a grid of lead / 4, and
// continues the run `lead` before it from the extrapolated state:
//
//   sigma(t) = sigma(t_b) + (t - t_b) d sigma / dt    stresses (the fitted slopes)
//   v(t) = v(t_b)                                     velocities (constant on the ramp)
//   D, delta, dissipation at their rates over the window (extrapolate_point)
//
// The work of the wall and perforation pressures over the jump is their work
// over the window times int_{t_b}^{t} p / int_{window} p (a power
// proportional to p at constant velocities); the rest of the boundary work
// (the outer dashpots and far-field tractions at constant velocity) and the
// dissipation go on linearly. No jump is taken after t_r or after the
// breakdown, nor lands past t_r, within `lead` of a snapshot time or the end, nor past the time at which a
// crack edge's mean D would reach fully_damaged (less `lead`) or any point's
// D would grow by more than max_damage_step.
#include <limits>
#include <optional>
#include <vector>

#include "sdgfrac/engine/jump_decision.hpp"
#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/engine/stop_rules.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/front_solution.hpp"

namespace sdgfrac {

/// auto: on when t_r >= this many wave transit times (wave_transit_time).
inline constexpr double quiet_jump_auto_ratio = 200.0;

/// Whether the spec asks for the jump: on, or auto with t_r >=
/// quiet_jump_auto_ratio transits (never with the energy audit).
bool quiet_jump_requested(const RealisationSpec& spec);

/// The jump's times, in wave transit times T (wave_transit_time).
struct QuietJumpOptions {
  double interval = 0;           ///< flat fronts every 0.5 T while a jump may come
  double settle = 0;             ///< T: the first quiet front comes this long after the last event
  double window = 0;             ///< T: the rates come from fronts at least this far apart
  double lead = 0;               ///< T: the run continues this long before the predicted growth
  double min_jump = 0;           ///< 2 T: shorter jumps are not taken
  double max_damage_step = 0.1;  ///< largest rise of D at a point over one jump
  /// A crack point's change of debonded mode is an event when it moves the
  /// point's traction target (5) by more than this times p(t)
  /// (fracture::mode_change_traction); smaller changes are a point
  /// crossing a boundary of the contact law, where the law is continuous.
  /// 0: every change that moves it at all (the planner before the tolerance,
  /// bit for bit on the traced run). 0.001 gains 11-22 % of the tetrahedra
  /// but moved the breakdown of default-mesh seed 2 by +2.9 %, so it is not
  /// the default (docs/quiet-jump.md, "A mechanical rule for the contact events").
  double contact_tolerance = 0.0;
};
QuietJumpOptions quiet_jump_options(const RealisationSpec& spec);

/// The front b (FrontSolution::data(), blocks of 5 per Bernstein function:
/// sxx, syy, sxy, vx, vy) moved on by dt at `rate`: stresses b + dt rate,
/// velocities those of b. Pure.
std::vector<double> extrapolate_front(const std::vector<double>& b, const std::vector<double>& rate, double dt);

/// Least-squares slope, entry by entry, of values[i] against times[i]
/// (two samples or more at distinct times). Pure.
std::vector<double> fitted_rate(const std::vector<double>& times,
                                const std::vector<const std::vector<double>*>& values);

/// int_{t0}^{t1} p(s) ds of a pressure history, by Simpson's rule on 64 panels
/// (exact for the linear ramp while t1 <= t_r). Pure.
double pressure_integral(const sdg::Loading& loading, double t0, double t1);

class QuietJumpPlanner {
 public:
  QuietJumpPlanner(const RealisationSpec& spec, const mesh::Mesh& mesh, fracture::CrackInterface& cracks,
                   const fracture::CrackGrowth& growth, StopRules& stop_rules, double start_time);

  bool enabled() const { return enabled_; }
  /// Flat fronts every `interval` in (start, min(t_r, end)) (none when off).
  std::vector<double> flat_times(double start, double end) const;
  /// On every flat front of the run: may arm a jump; true when armed (end the segment here).
  bool on_flat_front(const sdg::ElastodynamicsRun& run, double t);
  bool armed() const { return target_.has_value(); }
  void disarm() { target_.reset(); }

  struct Landing {
    double from = 0, to = 0;    ///< t_b and the time the run continues from [s]
    std::vector<double> front;  ///< the front at `to` (RunSetup::initial_coefficients)
    double boundary_work = 0;   ///< boundary work over the jump [J/m]
  };
  /// Takes the armed jump: carries the crack interfaces to its target
  /// (InterfaceState::jump) and returns the front to continue from. The run
  /// must be the one whose flat front armed it.
  Landing land(const sdg::ElastodynamicsRun& run);

  int jumps() const { return jumps_; }
  double jumped_time() const { return jumped_; }  ///< simulated time skipped [s]
  /// One per flat front the planner looked at before t_r and the breakdown, in order.
  const std::vector<JumpDecision>& decisions() const { return decisions_; }

 private:
  struct Sample {
    double time = 0;
    sdg::FrontSolution front;
    std::vector<double> vertex_stress;  ///< sigma at every vertex (fracture::vertex_stress), 4 per vertex, column-major
    fracture::InterfaceState::PointsSnapshot points;
    double wall_work = 0, other_work = 0;  ///< the run's boundary work on pressure-loaded edges and the rest
  };
  Sample sample(const sdg::ElastodynamicsRun& run, double t) const;
  struct Event {
    double time;
    JumpLimit settle;  ///< settle_growth, settle_full_damage or settle_landing
  };
  /// The last growth, full damage or landing (or the run's start).
  Event last_event() const;
  /// Whether a crack point of `now` (the current flat front, at t) changed its
  /// debonded mode since previous_ by more than the contact tolerance.
  bool mode_changed(const fracture::InterfaceState::PointsSnapshot& now, const sdg::FrontSolution& front,
                    double t) const;
  struct Target {
    double time;      ///< the time to jump to from the current front b (t_b): <= t_b when no jump
    JumpLimit limit;  ///< what set it
  };
  Target target(double t_b) const;

  const RealisationSpec& spec_;
  const mesh::Mesh& mesh_;
  fracture::CrackInterface& cracks_;
  const fracture::CrackGrowth& growth_;
  StopRules& stop_rules_;
  QuietJumpOptions options_;
  bool enabled_;
  bool broken_down_ = false;
  double segment_start_;
  fracture::InterfaceState::PointsSnapshot previous_;  ///< the crack points on the last flat front
  double last_mode_change_ = -std::numeric_limits<double>::infinity();
  std::vector<Sample> window_;  ///< the quiet flat fronts since quiet_from (the last is the current one)
  std::optional<double> target_;
  int jumps_ = 0;
  double jumped_ = 0;
  std::vector<JumpDecision> decisions_;
};

}  // namespace sdgfrac
