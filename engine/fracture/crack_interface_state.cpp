// The interface state of the crack edges: their points, targets and update after a tent.
#include "sdgfrac/fracture/crack_interface_state.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sdgfrac/fracture/damage.hpp"
#include "sdgfrac/fracture/perforation.hpp"

namespace sdgfrac::fracture {

InterfaceState::InterfaceState(const CrackSet& cracks, const DamageModel& model, const sdg::Loading& loading,
                               std::vector<double> vertex_strength, int points_per_edge)
    : cracks_(&cracks),
      model_(model),
      loading_(loading),
      strength_(std::move(vertex_strength)),
      rule_(gauss_legendre(points_per_edge)) {
  validate(model_);
  const mesh::Mesh& mesh = cracks.mesh();
  if (strength_.size() != mesh.vertex_count())
    throw std::invalid_argument("CrackInterface: one strength per vertex expected");
  slots_.resize(mesh.edge_count());
  for (int e : cracks.crack_edges()) {
    if (!cracks.is_perforation(e))
      throw std::invalid_argument("InterfaceState: crack edge " + std::to_string(e) + " is not a perforation");
    Slot& c = slots_[static_cast<std::size_t>(e)];
    c.damaged_at = 0.0;
    c.points.assign(rule_.points.size(), InterfacePoint{});
    for (auto& p : c.points) p.damage = 1.0, p.mode = {ContactMode::contact_stick, 0.0};  // closed, debonded
  }
}

const InterfaceState::Slot& InterfaceState::slot(int edge) const {
  const Slot& c = slots_.at(static_cast<std::size_t>(edge));
  if (!cracks_->is_crack(edge)) throw std::invalid_argument("edge " + std::to_string(edge) + " is not a crack");
  return c;
}

void InterfaceState::start_edge(int edge, double tau_vertex0, double tau_vertex1) {
  Slot c;
  for (double xi : rule_.points) {
    InterfacePoint p;
    p.time = (1 - xi) * tau_vertex0 + xi * tau_vertex1;  // on the front
    c.points.push_back(p);  // D = 0: the mode has no weight until the first update selects it
  }
  slots_.at(static_cast<std::size_t>(edge)) = std::move(c);
}

double InterfaceState::strength_at(int edge, double xi) const {
  const auto& v = cracks_->mesh().edges.at(static_cast<std::size_t>(edge)).vertices;
  return (1 - xi) * strength_[v[0]] + xi * strength_[v[1]];
}

Eigen::Vector2d InterfaceState::open_traction(int edge, double t) const {
  return cracks_->pressurised(edge) ? pressurised_face_traction(loading_.pressure(t)) : Eigen::Vector2d::Zero();
}

double InterfaceState::damage_at(int edge, double xi, sdg::DamageView view) const {
  if (view == sdg::DamageView::predicted) {
    const Slot& p = slots_.at(static_cast<std::size_t>(edge));
    if (!p.predicted.empty()) return interpolate_damage(rule_, p.corrected, xi);
  }
  return interpolate_damage(rule_, slot(edge).points, xi);
}

DebondedMode InterfaceState::mode_at(int edge, double xi) const {
  const Slot& c = slot(edge);
  std::size_t best = 0;
  for (std::size_t q = 1; q < rule_.points.size(); ++q)
    if (std::abs(rule_.points[q] - xi) < std::abs(rule_.points[best] - xi)) best = q;
  return c.points[best].mode;
}

InterfaceTargets InterfaceState::targets(int edge, double xi, double t, const RiemannSide& plus,
                                         const RiemannSide& minus, sdg::DamageView view) const {
  return targets_with_damage(edge, xi, t, plus, minus, damage_at(edge, xi, view));
}

InterfaceTargets InterfaceState::targets_with_damage(int edge, double xi, double t, const RiemannSide& plus,
                                                     const RiemannSide& minus, double damage) const {
  return interface_targets_in_mode(plus, minus, damage, open_traction(edge, t), model_.friction, mode_at(edge, xi));
}

namespace {
/// All values of f(i), i < n, equal.
template <class F>
bool all_equal(std::size_t n, F f) {
  for (std::size_t i = 1; i < n; ++i)
    if (!(f(i) == f(0))) return false;
  return true;
}
bool same_mode(const DebondedMode& a, const DebondedMode& b) {
  return a.mode == b.mode && a.slip_direction == b.slip_direction;
}
}  // namespace

bool InterfaceState::uniform_state(int edge, sdg::DamageView view) const {
  const std::vector<InterfacePoint>& p = slot(edge).points;
  if (view == sdg::DamageView::predicted && has_prediction(edge)) {
    const std::vector<double>& corrected = slots_.at(static_cast<std::size_t>(edge)).corrected;
    return all_equal(corrected.size(), [&](std::size_t i) { return corrected[i]; }) &&
           all_equal(p.size(), [&](std::size_t i) { return same_mode(p[i].mode, p[0].mode); });
  }
  return all_equal(p.size(), [&](std::size_t i) { return p[i].damage; }) &&
         all_equal(p.size(), [&](std::size_t i) { return same_mode(p[i].mode, p[0].mode); });
}

sdg::AffineTarget InterfaceState::affine_targets_with_damage(int edge, double xi, double t, const Eigen::Vector2d& z,
                                                             double damage) const {
  return interface_affine_in_mode(z, z, damage, open_traction(edge, t), model_.friction, mode_at(edge, xi));
}

sdg::AffineTarget InterfaceState::affine_targets(int edge, double xi, double t, const Eigen::Vector2d& z,
                                                 sdg::DamageView view) const {
  return affine_targets_with_damage(edge, xi, t, z, damage_at(edge, xi, view));
}

std::vector<InterfacePoint> InterfaceState::advanced_points(int edge, const IntervalFunction& interval,
                                                            const TraceFunction& traces, DamageTargetRule rule,
                                                            const std::vector<double>* solve_damage) const {
  const Slot& c = slot(edge);
  if (solve_damage && solve_damage->size() != c.points.size())
    throw std::invalid_argument("advanced_points: one solve damage per point expected");
  const bool perforation = cracks_->is_perforation(edge);
  std::vector<InterfacePoint> out = c.points;
  for (std::size_t q = 0; q < out.size(); ++q) {
    const double xi = rule_.points[q];
    const SweptInterval iv = interval(xi);
    const InterfacePoint& p = c.points[q];
    if (std::abs(p.time - iv.start) > 1e-9 * std::max(std::abs(iv.end), 1e-12))
      throw std::logic_error("crack edge " + std::to_string(edge) + ": point at time " + std::to_string(p.time) +
                             " but the facet starts at " + std::to_string(iv.start));
    if (iv.end == iv.start) continue;  // the far end of the facet sweeps nothing
    const auto [p0, m0] = traces(xi, iv.start);
    const auto [p1, m1] = traces(xi, iv.end);
    const Eigen::Vector2d S0 = open_traction(edge, iv.start), S1 = open_traction(edge, iv.end);
    // The targets the solve used: lagged (or corrected) damage, lagged mode.
    const double D = solve_damage ? (*solve_damage)[q] : p.damage;
    const InterfaceTargets a = interface_targets_in_mode(p0, m0, D, S0, model_.friction, p.mode);
    const InterfaceTargets b = interface_targets_in_mode(p1, m1, D, S1, model_.friction, p.mode);
    InterfacePoint next = advance_point(p, a, b, iv.end, model_, strength_at(edge, xi), rule);
    next.time = iv.end;
    if (perforation) next.damage = 1.0;
    next.mode = select_debonded_mode(p1, m1, S1, model_.friction, next.jump[0]);  // for the next tent
    out[q] = next;
  }
  return out;
}

void InterfaceState::commit(int edge, std::vector<InterfacePoint> points) {
  if (!cracks_->is_crack(edge) || points.size() != rule_.points.size())
    throw std::invalid_argument("commit: not a crack edge or wrong point count");
  Slot& c = slots_[static_cast<std::size_t>(edge)];
  c.points = std::move(points);
  if (std::isfinite(c.damaged_at)) return;
  double D = 0, latest = -std::numeric_limits<double>::infinity();
  for (std::size_t q = 0; q < c.points.size(); ++q) {
    D += rule_.weights[q] * c.points[q].damage;
    latest = std::max(latest, c.points[q].time);
  }
  if (D >= fully_damaged) c.damaged_at = latest;
}

DamageTargetRule InterfaceState::default_rule() const {
  return model_.predictor_corrector ? DamageTargetRule::trapezoidal : DamageTargetRule::lagged;
}

void InterfaceState::advance(int edge, const IntervalFunction& interval, const TraceFunction& traces) {
  commit(edge, advanced_points(edge, interval, traces, default_rule()));
}

void InterfaceState::advance_facet(int edge, int pitched_vertex, double t_bottom, double t_top, double far_time,
                                   const TraceFunction& traces) {
  const auto& ev = cracks_->mesh().edges.at(static_cast<std::size_t>(edge)).vertices;
  if (pitched_vertex != ev[0] && pitched_vertex != ev[1])
    throw std::invalid_argument("advance_facet: vertex " + std::to_string(pitched_vertex) + " is not on edge " +
                                std::to_string(edge));
  const bool from_start = pitched_vertex == ev[0];
  auto interval = [=](double xi) {
    return swept_interval(from_start ? xi : 1 - xi, t_bottom, t_top, far_time);  // s = 0 at the pitched vertex
  };
  advance(edge, interval, traces);
}

void InterfaceState::predict(int edge, const IntervalFunction& interval, const TraceFunction& traces) {
  const std::vector<InterfacePoint> next = advanced_points(edge, interval, traces, DamageTargetRule::trapezoidal);
  const std::vector<InterfacePoint>& old = slot(edge).points;
  Slot& p = slots_[static_cast<std::size_t>(edge)];
  p.predicted.resize(next.size());
  p.corrected.resize(next.size());
  for (std::size_t q = 0; q < next.size(); ++q) {
    p.predicted[q] = next[q].damage;
    p.corrected[q] = corrector_damage(old[q].damage, next[q].damage);
  }
}

void InterfaceState::correct(int edge, const IntervalFunction& interval, const TraceFunction& traces) {
  Slot& p = slots_.at(static_cast<std::size_t>(edge));
  if (p.predicted.empty()) throw std::logic_error("correct: crack edge " + std::to_string(edge) + " has no prediction");
  commit(edge, advanced_points(edge, interval, traces, DamageTargetRule::trapezoidal, &p.corrected));
  p.predicted.clear();
  p.corrected.clear();
}

double InterfaceState::total(double InterfacePoint::*value) const {
  double sum = 0;
  for (int e : cracks_->crack_edges()) {
    const std::vector<InterfacePoint>& p = slots_[static_cast<std::size_t>(e)].points;
    const double L = edge_frame(cracks_->mesh(), e).length;
    for (std::size_t q = 0; q < p.size(); ++q) sum += rule_.weights[q] * L * (p[q].*value);
  }
  return sum;
}

double InterfaceState::dissipated_energy() const { return total(&InterfacePoint::dissipated); }

double InterfaceState::fluid_work() const { return total(&InterfacePoint::fluid_work); }

void InterfaceState::restore_edge(int edge, std::vector<InterfacePoint> points, double damaged_at) {
  if (!cracks_->is_crack(edge) || points.size() != rule_.points.size())
    throw std::invalid_argument("restore_edge: not a crack edge or wrong point count");
  Slot& c = slots_[static_cast<std::size_t>(edge)];
  c.points = std::move(points);
  c.damaged_at = damaged_at;
  c.predicted.clear();
  c.corrected.clear();
}

InterfaceState::PointsSnapshot InterfaceState::snapshot() const {
  PointsSnapshot s;
  for (int e : cracks_->crack_edges()) s.emplace_back(e, slot(e).points);
  return s;
}

void InterfaceState::jump(const PointsSnapshot& earlier, double from, double t, double work_ratio) {
  std::vector<const std::vector<InterfacePoint>*> before(slots_.size(), nullptr);
  for (const auto& [e, points] : earlier) before[static_cast<std::size_t>(e)] = &points;
  const std::vector<int> edges = cracks_->crack_edges();
  for (int e : edges) {
    std::vector<InterfacePoint> points = slot(e).points;
    const auto* a = before[static_cast<std::size_t>(e)];
    for (std::size_t q = 0; q < points.size(); ++q) {
      if (std::abs(points[q].time - from) > 1e-9 * std::abs(from))
        throw std::logic_error("InterfaceState::jump: the crack points are not on one flat front");
      if (a) {
        points[q] = extrapolate_point((*a)[q], points[q], t, work_ratio);
      } else {
        points[q].time = t;
      }
    }
    commit(e, std::move(points));
  }
}

}  // namespace sdgfrac::fracture
