// Crack interfaces of one realisation: state on crack edges and their targets.
#include "sdgfrac/fracture/crack_interface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sdgfrac/fracture/damage.hpp"
#include "sdgfrac/fracture/perforation.hpp"

namespace sdgfrac::fracture {

CrackInterface::CrackInterface(const mesh::Mesh& mesh, const DamageModel& model, const Loading& loading,
                               std::vector<double> vertex_strength, int points_per_edge)
    : mesh_(&mesh), model_(model), loading_(loading), strength_(std::move(vertex_strength)),
      rule_(gauss_legendre(points_per_edge)) {
  validate(model_);
  if (strength_.size() != mesh.vertex_count())
    throw std::invalid_argument("CrackInterface: one strength per vertex expected");
  crack_of_edge_.assign(mesh.edge_count(), -1);
  is_crack_.assign(mesh.edge_count(), false);
  for (int e : perforation_edges(mesh)) {
    CrackEdge c;
    c.edge = e;
    c.perforation = true;
    c.points.assign(rule_.points.size(), InterfacePoint{});
    for (auto& p : c.points) p.damage = 1.0;  // fully debonded from the start
    crack_of_edge_[e] = static_cast<int>(cracks_.size());
    is_crack_[e] = true;
    cracks_.push_back(std::move(c));
  }
  update_connectivity();
}

const CrackEdge& CrackInterface::crack(int edge) const {
  const int c = crack_of_edge_.at(static_cast<std::size_t>(edge));
  if (c < 0) throw std::invalid_argument("edge " + std::to_string(edge) + " is not a crack");
  return cracks_[c];
}

void CrackInterface::add_crack(int edge, double tau_vertex0, double tau_vertex1) {
  const auto& e = mesh_->edges.at(static_cast<std::size_t>(edge));
  if (e.tag != mesh::EdgeTag::interior)
    throw std::invalid_argument("add_crack: edge " + std::to_string(edge) + " is not an interior edge");
  if (is_crack_[edge]) throw std::invalid_argument("add_crack: edge " + std::to_string(edge) + " is already a crack");
  CrackEdge c;
  c.edge = edge;
  c.created = std::min(tau_vertex0, tau_vertex1);
  for (double xi : rule_.points) {
    InterfacePoint p;
    p.time = (1 - xi) * tau_vertex0 + xi * tau_vertex1;  // on the front
    c.points.push_back(p);
  }
  crack_of_edge_[edge] = static_cast<int>(cracks_.size());
  is_crack_[edge] = true;
  cracks_.push_back(std::move(c));
  update_connectivity();
}

void CrackInterface::update_connectivity() { connected_ = wellbore_connected(*mesh_, is_crack_); }

double CrackInterface::strength_at(int edge, double xi) const {
  const auto& v = mesh_->edges.at(static_cast<std::size_t>(edge)).vertices;
  return (1 - xi) * strength_[v[0]] + xi * strength_[v[1]];
}

bool CrackInterface::pressurised(int edge) const {
  const CrackEdge& c = crack(edge);
  return c.perforation || (loading_.pressure_in_new_cracks && connected_[edge]);
}

Eigen::Vector2d CrackInterface::open_traction(int edge, double t) const {
  return pressurised(edge) ? pressurised_face_traction(loading_.pressure(t)) : Eigen::Vector2d::Zero();
}

double CrackInterface::damage_at(int edge, double xi) const {
  return interpolate_damage(rule_, crack(edge).points, xi);
}

InterfaceTargets CrackInterface::targets(int edge, double xi, double t, const RiemannSide& plus,
                                         const RiemannSide& minus) const {
  return interface_targets(plus, minus, damage_at(edge, xi), open_traction(edge, t), model_.friction);
}

InterfaceTargets CrackInterface::targets_with_damage(int edge, double t, const RiemannSide& plus,
                                                     const RiemannSide& minus, double damage) const {
  return interface_targets(plus, minus, damage, open_traction(edge, t), model_.friction);
}

std::vector<InterfacePoint> CrackInterface::advanced_points(int edge, int pitched_vertex, double t_bottom,
                                                            double t_top, double far_time,
                                                            const TraceFunction& traces,
                                                            DamageTargetRule rule) const {
  const CrackEdge& c = crack(edge);
  const auto& ev = mesh_->edges[edge].vertices;
  if (pitched_vertex != ev[0] && pitched_vertex != ev[1])
    throw std::invalid_argument("advanced_points: vertex " + std::to_string(pitched_vertex) + " is not on edge " +
                                std::to_string(edge));
  const bool from_start = pitched_vertex == ev[0];
  std::vector<InterfacePoint> out = c.points;
  for (std::size_t q = 0; q < out.size(); ++q) {
    const double xi = rule_.points[q];
    const double s = from_start ? xi : 1 - xi;  // 0 at the pitched vertex V
    const SweptInterval iv = swept_interval(s, t_bottom, t_top, far_time);
    const InterfacePoint& p = c.points[q];
    if (std::abs(p.time - iv.start) > 1e-9 * std::max(std::abs(iv.end), 1e-12))
      throw std::logic_error("crack edge " + std::to_string(edge) + ": point at time " + std::to_string(p.time) +
                             " but the facet starts at " + std::to_string(iv.start));
    const double D = p.damage;
    const auto [p0, m0] = traces(xi, iv.start);
    const auto [p1, m1] = traces(xi, iv.end);
    const InterfaceTargets a = interface_targets(p0, m0, D, open_traction(edge, iv.start), model_.friction);
    const InterfaceTargets b = interface_targets(p1, m1, D, open_traction(edge, iv.end), model_.friction);
    InterfacePoint next = advance_point(p, a, b, iv.end, model_, strength_at(edge, xi), rule);
    next.time = iv.end;
    if (c.perforation) next.damage = 1.0;
    out[q] = next;
  }
  return out;
}

void CrackInterface::commit(int edge, std::vector<InterfacePoint> points) {
  const int c = crack_of_edge_.at(static_cast<std::size_t>(edge));
  if (c < 0 || points.size() != rule_.points.size())
    throw std::invalid_argument("commit: not a crack edge or wrong point count");
  cracks_[c].points = std::move(points);
}

void CrackInterface::advance_facet(int edge, int pitched_vertex, double t_bottom, double t_top, double far_time,
                                   const TraceFunction& traces) {
  const auto rule = model_.predictor_corrector ? DamageTargetRule::trapezoidal : DamageTargetRule::lagged;
  commit(edge, advanced_points(edge, pitched_vertex, t_bottom, t_top, far_time, traces, rule));
}

double CrackInterface::dissipated_energy() const {
  double total = 0;
  for (const CrackEdge& c : cracks_) {
    const double L = edge_frame(*mesh_, c.edge).length;
    for (std::size_t q = 0; q < c.points.size(); ++q) total += rule_.weights[q] * L * c.points[q].dissipated;
  }
  return total;
}

double CrackInterface::fluid_work() const {
  double total = 0;
  for (const CrackEdge& c : cracks_) {
    const double L = edge_frame(*mesh_, c.edge).length;
    for (std::size_t q = 0; q < c.points.size(); ++q) total += rule_.weights[q] * L * c.points[q].fluid_work;
  }
  return total;
}

CrackNetwork CrackInterface::network() const {
  CrackNetwork net;
  for (const CrackEdge& c : cracks_) {
    net.edges.push_back(mesh_->edges[c.edge].vertices);
    double D = 0, opening = 0;
    for (std::size_t q = 0; q < c.points.size(); ++q)
      D += rule_.weights[q] * c.points[q].damage, opening += rule_.weights[q] * c.points[q].jump[0];
    net.damage.push_back(D);
    net.opening.push_back(opening);
    net.perforation.push_back(mesh_->edges[c.edge].perforation);
  }
  return net;
}

}  // namespace sdgfrac::fracture
