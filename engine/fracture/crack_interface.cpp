// Crack interfaces of one realisation: state on crack edges and their targets.
#include "sdgfrac/fracture/crack_interface.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sdgfrac/fracture/damage.hpp"
#include "sdgfrac/fracture/perforation.hpp"

namespace sdgfrac::fracture {

CrackInterface::CrackInterface(const mesh::Mesh& mesh, const DamageModel& model, const sdg::Loading& loading,
                               std::vector<double> vertex_strength, int points_per_edge)
    : mesh_(&mesh),
      model_(model),
      loading_(loading),
      strength_(std::move(vertex_strength)),
      rule_(gauss_legendre(points_per_edge)) {
  validate(model_);
  if (strength_.size() != mesh.vertex_count())
    throw std::invalid_argument("CrackInterface: one strength per vertex expected");
  slots_.resize(mesh.edge_count());
  predictions_.resize(mesh.edge_count());
  connected_.assign(mesh.edge_count(), 0);
  for (int e : perforation_edges(mesh)) {
    CrackEdge& c = slots_[e];
    c.edge = e;
    c.perforation = true;
    c.damaged_at = 0.0;
    c.points.assign(rule_.points.size(), InterfacePoint{});
    for (auto& p : c.points) p.damage = 1.0, p.mode = {ContactMode::contact_stick, 0.0};  // closed, debonded
    order_.push_back(e);
  }
  update_connectivity();
}

std::vector<int> CrackInterface::crack_edges() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return edges_in_mesh_order_unlocked();
}

// Concurrent tents may add cracks in any order; every listing and every sum
// over crack edges goes by mesh edge index so that results do not depend on
// the thread count.
std::vector<int> CrackInterface::edges_in_mesh_order_unlocked() const {
  std::vector<int> sorted = order_;
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

std::size_t CrackInterface::crack_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return order_.size();
}

std::vector<bool> CrackInterface::cracked_edges_unlocked() const {
  std::vector<bool> flags(slots_.size(), false);
  for (int e : order_) flags[e] = true;
  return flags;
}

std::vector<bool> CrackInterface::cracked_edges() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cracked_edges_unlocked();
}

const CrackEdge& CrackInterface::crack(int edge) const {
  const CrackEdge& c = slots_.at(static_cast<std::size_t>(edge));
  if (c.edge < 0) throw std::invalid_argument("edge " + std::to_string(edge) + " is not a crack");
  return c;
}

void CrackInterface::add_crack(int edge, double tau_vertex0, double tau_vertex1) {
  const auto& e = mesh_->edges.at(static_cast<std::size_t>(edge));
  if (e.tag != mesh::EdgeTag::interior)
    throw std::invalid_argument("add_crack: edge " + std::to_string(edge) + " is not an interior edge");
  if (is_crack(edge)) throw std::invalid_argument("add_crack: edge " + std::to_string(edge) + " is already a crack");
  CrackEdge c;
  c.edge = edge;
  c.created = std::min(tau_vertex0, tau_vertex1);
  for (double xi : rule_.points) {
    InterfacePoint p;
    p.time = (1 - xi) * tau_vertex0 + xi * tau_vertex1;  // on the front
    c.points.push_back(p);  // D = 0: the mode has no weight until the first update selects it
  }
  std::lock_guard<std::mutex> lock(mutex_);
  slots_[edge] = std::move(c);
  order_.push_back(edge);
  update_connectivity();
}

void CrackInterface::update_connectivity() {
  const std::vector<bool> flags = wellbore_connected(*mesh_, cracked_edges_unlocked());
  for (std::size_t e = 0; e < flags.size(); ++e)
    std::atomic_ref<std::uint8_t>(connected_[e]).store(flags[e] ? 1 : 0, std::memory_order_relaxed);
}

double CrackInterface::strength_at(int edge, double xi) const {
  const auto& v = mesh_->edges.at(static_cast<std::size_t>(edge)).vertices;
  return (1 - xi) * strength_[v[0]] + xi * strength_[v[1]];
}

bool CrackInterface::pressurised(int edge) const {
  const CrackEdge& c = crack(edge);
  if (c.perforation) return true;
  if (!loading_.pressure_in_new_cracks) return false;
  return std::atomic_ref<std::uint8_t>(const_cast<std::uint8_t&>(connected_[edge])).load(std::memory_order_relaxed);
}

Eigen::Vector2d CrackInterface::open_traction(int edge, double t) const {
  return pressurised(edge) ? pressurised_face_traction(loading_.pressure(t)) : Eigen::Vector2d::Zero();
}

double CrackInterface::damage_at(int edge, double xi, sdg::DamageView view) const {
  if (view == sdg::DamageView::predicted) {
    const Prediction& p = predictions_.at(static_cast<std::size_t>(edge));
    if (!p.predicted.empty()) return interpolate_damage(rule_, p.corrected, xi);
  }
  return interpolate_damage(rule_, crack(edge).points, xi);
}

DebondedMode CrackInterface::mode_at(int edge, double xi) const {
  const CrackEdge& c = crack(edge);
  std::size_t best = 0;
  for (std::size_t q = 1; q < rule_.points.size(); ++q)
    if (std::abs(rule_.points[q] - xi) < std::abs(rule_.points[best] - xi)) best = q;
  return c.points[best].mode;
}

InterfaceTargets CrackInterface::targets(int edge, double xi, double t, const RiemannSide& plus,
                                         const RiemannSide& minus, sdg::DamageView view) const {
  return targets_with_damage(edge, xi, t, plus, minus, damage_at(edge, xi, view));
}

InterfaceTargets CrackInterface::targets_with_damage(int edge, double xi, double t, const RiemannSide& plus,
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

bool CrackInterface::uniform_state(int edge, sdg::DamageView view) const {
  const std::vector<InterfacePoint>& p = crack(edge).points;
  if (view == sdg::DamageView::predicted && has_prediction(edge)) {
    const std::vector<double>& corrected = predictions_.at(static_cast<std::size_t>(edge)).corrected;
    return all_equal(corrected.size(), [&](std::size_t i) { return corrected[i]; }) &&
           all_equal(p.size(), [&](std::size_t i) { return same_mode(p[i].mode, p[0].mode); });
  }
  return all_equal(p.size(), [&](std::size_t i) { return p[i].damage; }) &&
         all_equal(p.size(), [&](std::size_t i) { return same_mode(p[i].mode, p[0].mode); });
}

sdg::AffineTarget CrackInterface::affine_targets_with_damage(int edge, double xi, double t, const Eigen::Vector2d& z,
                                                             double damage) const {
  return interface_affine_in_mode(z, z, damage, open_traction(edge, t), model_.friction, mode_at(edge, xi));
}

sdg::AffineTarget CrackInterface::affine_targets(int edge, double xi, double t, const Eigen::Vector2d& z,
                                                 sdg::DamageView view) const {
  return affine_targets_with_damage(edge, xi, t, z, damage_at(edge, xi, view));
}

std::vector<InterfacePoint> CrackInterface::advanced_points(int edge, const IntervalFunction& interval,
                                                            const TraceFunction& traces, DamageTargetRule rule,
                                                            const std::vector<double>* solve_damage) const {
  const CrackEdge& c = crack(edge);
  if (solve_damage && solve_damage->size() != c.points.size())
    throw std::invalid_argument("advanced_points: one solve damage per point expected");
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
    if (c.perforation) next.damage = 1.0;
    next.mode = select_debonded_mode(p1, m1, S1, model_.friction, next.jump[0]);  // for the next tent
    out[q] = next;
  }
  return out;
}

std::vector<InterfacePoint> CrackInterface::advanced_points(int edge, int pitched_vertex, double t_bottom, double t_top,
                                                            double far_time, const TraceFunction& traces,
                                                            DamageTargetRule rule) const {
  const auto& ev = mesh_->edges.at(static_cast<std::size_t>(edge)).vertices;
  if (pitched_vertex != ev[0] && pitched_vertex != ev[1])
    throw std::invalid_argument("advanced_points: vertex " + std::to_string(pitched_vertex) + " is not on edge " +
                                std::to_string(edge));
  const bool from_start = pitched_vertex == ev[0];
  auto interval = [=](double xi) {
    return swept_interval(from_start ? xi : 1 - xi, t_bottom, t_top, far_time);  // s = 0 at the pitched vertex
  };
  return advanced_points(edge, interval, traces, rule);
}

void CrackInterface::commit(int edge, std::vector<InterfacePoint> points) {
  if (!is_crack(edge) || points.size() != rule_.points.size())
    throw std::invalid_argument("commit: not a crack edge or wrong point count");
  CrackEdge& c = slots_[edge];
  c.points = std::move(points);
  if (std::isfinite(c.damaged_at)) return;
  double D = 0, latest = -std::numeric_limits<double>::infinity();
  for (std::size_t q = 0; q < c.points.size(); ++q) {
    D += rule_.weights[q] * c.points[q].damage;
    latest = std::max(latest, c.points[q].time);
  }
  if (D >= fully_damaged) c.damaged_at = latest;
}

DamageTargetRule CrackInterface::default_rule() const {
  return model_.predictor_corrector ? DamageTargetRule::trapezoidal : DamageTargetRule::lagged;
}

void CrackInterface::advance(int edge, const IntervalFunction& interval, const TraceFunction& traces) {
  commit(edge, advanced_points(edge, interval, traces, default_rule()));
}

void CrackInterface::advance_facet(int edge, int pitched_vertex, double t_bottom, double t_top, double far_time,
                                   const TraceFunction& traces) {
  commit(edge, advanced_points(edge, pitched_vertex, t_bottom, t_top, far_time, traces, default_rule()));
}

void CrackInterface::predict(int edge, const IntervalFunction& interval, const TraceFunction& traces) {
  const std::vector<InterfacePoint> next = advanced_points(edge, interval, traces, DamageTargetRule::trapezoidal);
  const std::vector<InterfacePoint>& old = crack(edge).points;
  Prediction& p = predictions_[static_cast<std::size_t>(edge)];
  p.predicted.resize(next.size());
  p.corrected.resize(next.size());
  for (std::size_t q = 0; q < next.size(); ++q) {
    p.predicted[q] = next[q].damage;
    p.corrected[q] = corrector_damage(old[q].damage, next[q].damage);
  }
}

void CrackInterface::correct(int edge, const IntervalFunction& interval, const TraceFunction& traces) {
  Prediction& p = predictions_.at(static_cast<std::size_t>(edge));
  if (p.predicted.empty()) throw std::logic_error("correct: crack edge " + std::to_string(edge) + " has no prediction");
  commit(edge, advanced_points(edge, interval, traces, DamageTargetRule::trapezoidal, &p.corrected));
  p.predicted.clear();
  p.corrected.clear();
}

double CrackInterface::dissipated_energy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  double total = 0;
  for (int e : edges_in_mesh_order_unlocked()) {
    const CrackEdge& c = slots_[e];
    const double L = edge_frame(*mesh_, e).length;
    for (std::size_t q = 0; q < c.points.size(); ++q) total += rule_.weights[q] * L * c.points[q].dissipated;
  }
  return total;
}

double CrackInterface::fluid_work() const {
  std::lock_guard<std::mutex> lock(mutex_);
  double total = 0;
  for (int e : edges_in_mesh_order_unlocked()) {
    const CrackEdge& c = slots_[e];
    const double L = edge_frame(*mesh_, e).length;
    for (std::size_t q = 0; q < c.points.size(); ++q) total += rule_.weights[q] * L * c.points[q].fluid_work;
  }
  return total;
}

CrackNetwork CrackInterface::network() const {
  std::lock_guard<std::mutex> lock(mutex_);
  CrackNetwork net;
  for (int e : edges_in_mesh_order_unlocked()) {
    const CrackEdge& c = slots_[e];
    net.edges.push_back(mesh_->edges[e].vertices);
    double D = 0, opening = 0;
    for (std::size_t q = 0; q < c.points.size(); ++q)
      D += rule_.weights[q] * c.points[q].damage, opening += rule_.weights[q] * c.points[q].jump[0];
    net.damage.push_back(D);
    net.opening.push_back(opening);
    net.perforation.push_back(mesh_->edges[e].perforation);
    net.damaged_at.push_back(c.damaged_at);
  }
  return net;
}

}  // namespace sdgfrac::fracture
