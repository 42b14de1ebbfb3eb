// Quiet-stretch jump (quiet_jump.hpp, docs/quiet-jump.md).
#include "sdgfrac/engine/quiet_jump.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

#include "sdgfrac/engine/quasi_static_start.hpp"
#include "sdgfrac/fracture/contact.hpp"
#include "sdgfrac/sdg/edge_frame.hpp"

namespace sdgfrac {

namespace {

/// Barycentric coordinates of x in triangle t.
Eigen::Vector3d barycentric(const mesh::Mesh& mesh, int t, const mesh::Point& x) {
  const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
  const mesh::Point &p0 = mesh.vertices[tri[0]], &p1 = mesh.vertices[tri[1]], &p2 = mesh.vertices[tri[2]];
  Eigen::Matrix2d m;
  m.col(0) = p1 - p0, m.col(1) = p2 - p0;
  const Eigen::Vector2d l = m.partialPivLu().solve(x - p0);
  return {1 - l[0] - l[1], l[0], l[1]};
}

/// The trace of one side of a crack point on a front: traction sigma n and
/// velocity in the edge's local frame.
fracture::RiemannSide side_trace(const sdg::FrontSolution& front, int t, const Eigen::Vector3d& lambda,
                                 const sdg::EdgeFrame& frame, const Eigen::Vector2d& impedance) {
  const sdg::State q = front.evaluate(t, lambda);
  Eigen::Matrix2d sigma;
  sigma << q[0], q[2], q[2], q[1];
  return {frame.to_local(sigma * frame.n), frame.to_local(Eigen::Vector2d(q[3], q[4])), impedance};
}

/// Where a crack point lies: its edge's frame and its barycentric coordinates
/// in the triangles on either side (geometry only, the same on every front).
struct CrackPointPlace {
  sdg::EdgeFrame frame;
  int plus_triangle, minus_triangle;
  Eigen::Vector3d plus_lambda, minus_lambda;
};

/// The place of the point s in [0, 1] along crack edge e.
CrackPointPlace crack_point_place(const mesh::Mesh& mesh, int e, double s) {
  const auto& edge = mesh.edges[static_cast<std::size_t>(e)];
  const sdg::EdgeFrame frame = sdg::edge_frame(mesh, e);
  const mesh::Point x = frame.origin + s * frame.length * frame.tangent;
  return {frame, edge.triangles[0], edge.triangles[1], barycentric(mesh, edge.triangles[0], x),
          barycentric(mesh, edge.triangles[1], x)};
}

/// The traces of both sides of a crack point on a front.
std::pair<fracture::RiemannSide, fracture::RiemannSide> point_traces(const CrackPointPlace& at,
                                                                     const sdg::FrontSolution& front,
                                                                     const Eigen::Vector2d& impedance) {
  return {side_trace(front, at.plus_triangle, at.plus_lambda, at.frame, impedance),
          side_trace(front, at.minus_triangle, at.minus_lambda, at.frame, impedance)};
}

Eigen::Vector2d impedance_of(const RealisationSpec& spec) {
  return {spec.material.density * spec.material.dilatational_speed(),
          spec.material.density * spec.material.shear_speed()};
}

bool same_mode(const fracture::DebondedMode& a, const fracture::DebondedMode& b) {
  if (a.mode != b.mode) return false;
  return a.mode != fracture::ContactMode::contact_slip || (a.slip_direction > 0) == (b.slip_direction > 0);
}

}  // namespace

bool quiet_jump_requested(const RealisationSpec& spec) {
  if (spec.numerics.energy_audit) return false;  // the audit's tallies cover the solved tents only
  switch (spec.numerics.quiet_jump) {
    case QuietJump::off: return false;
    case QuietJump::on: return true;
    case QuietJump::automatic: break;
  }
  return spec.loading.ramp_time >= quiet_jump_auto_ratio * wave_transit_time(spec);
}

QuietJumpOptions quiet_jump_options(const RealisationSpec& spec) {
  const double transit = wave_transit_time(spec);
  QuietJumpOptions o;
  o.interval = 0.5 * transit;
  o.settle = transit;
  o.window = 1.5 * transit;
  o.lead = transit;
  o.min_jump = 2 * transit;
  return o;
}

std::vector<double> extrapolate_front(const std::vector<double>& b, const std::vector<double>& rate, double dt) {
  if (rate.size() != b.size() || b.size() % 5 != 0) throw std::invalid_argument("extrapolate_front: sizes differ");
  std::vector<double> c = b;
  for (std::size_t i = 0; i < c.size(); i += 5)
    for (std::size_t k = 0; k < 3; ++k) c[i + k] += dt * rate[i + k];  // sxx, syy, sxy; vx, vy stay
  return c;
}

std::vector<double> fitted_rate(const std::vector<double>& times,
                                const std::vector<const std::vector<double>*>& values) {
  const std::size_t n = times.size();
  if (n < 2 || values.size() != n) throw std::invalid_argument("fitted_rate: needs two samples or more");
  double mean = 0;
  for (double t : times) mean += t / static_cast<double>(n);
  double sxx = 0;
  for (double t : times) sxx += (t - mean) * (t - mean);
  if (!(sxx > 0)) throw std::invalid_argument("fitted_rate: the sample times coincide");
  std::vector<double> rate(values.front()->size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (values[i]->size() != rate.size()) throw std::invalid_argument("fitted_rate: sizes differ");
    const double w = (times[i] - mean) / sxx;
    for (std::size_t k = 0; k < rate.size(); ++k) rate[k] += w * (*values[i])[k];
  }
  return rate;
}

double pressure_integral(const sdg::Loading& loading, double t0, double t1) {
  constexpr int panels = 64;
  const double h = (t1 - t0) / panels;
  double sum = loading.pressure(t0) + loading.pressure(t1);
  for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4 : 2) * loading.pressure(t0 + i * h);
  return sum * h / 3;
}

QuietJumpPlanner::QuietJumpPlanner(const RealisationSpec& spec, const mesh::Mesh& mesh,
                                   fracture::CrackInterface& cracks, const fracture::CrackGrowth& growth,
                                   StopRules& stop_rules, double start_time)
    : spec_(spec),
      mesh_(mesh),
      cracks_(cracks),
      growth_(growth),
      stop_rules_(stop_rules),
      options_(quiet_jump_options(spec)),
      enabled_(quiet_jump_requested(spec)),
      segment_start_(start_time) {}

std::vector<double> QuietJumpPlanner::flat_times(double start, double end) const {
  std::vector<double> times;
  if (!enabled_) return times;
  const double last = std::min(spec_.loading.ramp_time, end);
  for (int k = 1; start + k * options_.interval < last * (1 - 1e-12); ++k)
    times.push_back(start + k * options_.interval);
  return times;
}

QuietJumpPlanner::Event QuietJumpPlanner::last_event() const {
  Event last{segment_start_, JumpLimit::settle_landing};  // a landing is an event: its own transient must settle
  for (const GrowthEvent& e : growth_.events())
    if (e.time > last.time) last = {e.time, JumpLimit::settle_growth};
  const fracture::InterfaceState& state = cracks_.state();
  for (int e : cracks_.crack_set().crack_edges())
    if (const double d = state.damaged_at(e); std::isfinite(d) && d > last.time)
      last = {d, JumpLimit::settle_full_damage};
  return last;
}

bool QuietJumpPlanner::mode_changed(const fracture::InterfaceState::PointsSnapshot& now,
                                    const sdg::FrontSolution& front, double t) const {
  const fracture::InterfaceState& state = cracks_.state();
  const double tolerance = options_.contact_tolerance * spec_.loading.pressure(t);
  const Eigen::Vector2d impedance = impedance_of(spec_);
  std::size_t i = 0;
  for (const auto& [e, points] : now) {
    while (i < previous_.size() && previous_[i].first < e) ++i;
    if (i == previous_.size() || previous_[i].first != e) continue;  // a new crack edge: an event of its own
    for (std::size_t q = 0; q < points.size(); ++q) {
      const fracture::DebondedMode& before = previous_[i].second[q].mode;
      if (same_mode(before, points[q].mode)) continue;
      const auto [plus, minus] =
          point_traces(crack_point_place(mesh_, e, state.quadrature().points[q]), front, impedance);
      if (fracture::mode_change_traction(plus, minus, points[q].damage, state.open_traction(e, t),
                                         state.model().friction, before, points[q].mode) > tolerance)
        return true;
    }
  }
  return false;
}

QuietJumpPlanner::Sample QuietJumpPlanner::sample(const sdg::ElastodynamicsRun& run, double t) const {
  Sample s{t, run.front(), {}, cracks_.state().snapshot(), 0.0, 0.0};
  const int n = static_cast<int>(mesh_.vertices.size());
  s.vertex_stress.resize(4 * static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const Eigen::Matrix2d sigma = fracture::vertex_stress(mesh_, s.front, v);
    std::copy(sigma.data(), sigma.data() + 4, s.vertex_stress.begin() + 4 * v);
  }
  const auto& work = run.ledger().boundary_work;
  for (std::size_t e = 0; e < work.size(); ++e)
    (mesh_.edges[e].tag == mesh::EdgeTag::wellbore_wall ? s.wall_work : s.other_work) += work[e];
  return s;
}

bool QuietJumpPlanner::on_flat_front(const sdg::ElastodynamicsRun& run, double t) {
  target_.reset();
  if (!enabled_ || broken_down_ || t >= spec_.loading.ramp_time) return false;
  if (stop_rules_.broken_down()) {  // the activation stage is dynamic: no more jumps
    broken_down_ = true;
    window_.clear();
    return false;
  }
  // A crack point whose debonded mode changed since the last flat front, by more than the tolerance, is an event too.
  fracture::InterfaceState::PointsSnapshot points = cracks_.state().snapshot();
  if (mode_changed(points, run.front(), t)) last_mode_change_ = t;
  previous_ = std::move(points);
  const Event event = last_event();
  const bool contact = last_mode_change_ > event.time;
  const double quiet_from = (contact ? last_mode_change_ : event.time) + options_.settle;
  const double slack = 1e-9 * t;
  if (t < quiet_from - slack || (!window_.empty() && window_.front().time < quiet_from - slack)) window_.clear();
  if (t < quiet_from - slack) {
    decisions_.push_back({t, contact ? JumpLimit::settle_contact : event.settle});
    return false;
  }
  window_.push_back(sample(run, t));
  // A long quiet stretch with an event predicted close ahead: the window
  // slides, at most three times its length (memory: one front per sample).
  while (window_.size() > 2 && window_.back().time - window_[1].time >= 3 * options_.window - slack)
    window_.erase(window_.begin());
  if (t - window_.front().time < options_.window - slack) {
    decisions_.push_back({t, JumpLimit::window});
    return false;
  }
  const Target to = target(t);
  if (to.time - t < options_.min_jump) {
    decisions_.push_back({t, to.limit});
    return false;
  }
  decisions_.push_back({t, to.limit, to.time});
  target_ = to.time;
  return true;
}

QuietJumpPlanner::Target QuietJumpPlanner::target(double t_b) const {
  const Sample& a = window_.front();
  const Sample& b = window_.back();
  const double t_a = a.time;
  // The run goes on for `lead` at least before the end and each snapshot (it must reach them).
  double horizon = std::min(spec_.loading.ramp_time, spec_.numerics.end_time - options_.lead);
  JumpLimit limit = JumpLimit::horizon;
  auto lower = [&horizon, &limit](double to, JumpLimit why) {
    if (to < horizon) horizon = to, limit = why;
  };
  for (double s : spec_.output.snapshot_times)
    if (s > t_b) lower(s - options_.lead, JumpLimit::horizon);
  // Damage: no edge may reach fully_damaged within `lead` of the landing, no
  // point may rise by more than max_damage_step.
  const fracture::InterfaceState& state = cracks_.state();
  const auto& weights = state.quadrature().weights;
  std::vector<const std::vector<fracture::InterfacePoint>*> before(mesh_.edge_count(), nullptr);
  for (const auto& [e, points] : a.points) before[static_cast<std::size_t>(e)] = &points;
  for (int e : cracks_.crack_set().crack_edges()) {
    const auto* pa = before[static_cast<std::size_t>(e)];
    if (!pa || std::isfinite(state.damaged_at(e))) continue;
    const auto& pb = state.points(e);
    double mean = 0, mean_rate = 0;
    for (std::size_t q = 0; q < pb.size(); ++q) {
      const double rate = (pb[q].damage - (*pa)[q].damage) / (t_b - t_a);
      mean += weights[q] * pb[q].damage;
      mean_rate += weights[q] * rate;
      if (rate > 0) lower(t_b + options_.max_damage_step / rate, JumpLimit::damage_step);
    }
    if (mean_rate > 0)
      lower(t_b + (fracture::fully_damaged - mean) / mean_rate - options_.lead, JumpLimit::full_damage_ahead);
  }
  if (horizon - t_b < options_.min_jump) return {t_b, limit};
  // Growth: rule (8) at every vertex on the extrapolated stress, on a grid
  // of lead / 4; the landing
  // is `lead` before the last grid time without growth. The stress rates are
  // least-squares slopes over the window's fronts (the waves left by the last
  // event average out).
  const int n = static_cast<int>(mesh_.vertices.size());
  std::vector<double> times;
  std::vector<const std::vector<double>*> series;
  for (const Sample& w : window_) times.push_back(w.time), series.push_back(&w.vertex_stress);
  const std::vector<double> rate = fitted_rate(times, series);
  auto grows_at = [&](double t) {
    for (int v = 0; v < n; ++v) {
      const Eigen::Map<const Eigen::Matrix2d> sigma(b.vertex_stress.data() + 4 * v), dsigma(rate.data() + 4 * v);
      if (growth_.would_grow(v, sigma + (t - t_b) * dsigma)) return true;
    }
    return false;
  };
  // Contact: the debonded mode of every crack point (contact.hpp) on the
  // extrapolated traces and opening must stay what it is at t_b; a face that
  // opens or closes, or starts or stops sliding, ends the linear stretch once
  // that moves its traction target by more than the contact tolerance.
  struct FacePoint {
    int edge;
    fracture::RiemannSide plus_a, plus_b, minus_a, minus_b;
    double opening_a, opening_b, damage;
    fracture::DebondedMode now;
  };
  std::vector<FacePoint> faces;
  const Eigen::Vector2d impedance = impedance_of(spec_);
  const double friction = state.model().friction;
  for (const auto& [e, points_a] : a.points) {
    if (mesh_.edges[static_cast<std::size_t>(e)].triangles[1] < 0) continue;
    const auto& points_b = state.points(e);
    for (std::size_t q = 0; q < points_b.size(); ++q) {
      const CrackPointPlace at = crack_point_place(mesh_, e, state.quadrature().points[q]);
      const auto [plus_a, minus_a] = point_traces(at, a.front, impedance);
      const auto [plus_b, minus_b] = point_traces(at, b.front, impedance);
      FacePoint f{e, plus_a, plus_b, minus_a, minus_b, points_a[q].jump[0], points_b[q].jump[0], points_b[q].damage,
                  {}};
      f.now = fracture::select_debonded_mode(f.plus_b, f.minus_b, state.open_traction(e, t_b), friction, f.opening_b);
      faces.push_back(f);
    }
  }
  auto mode_changes_at = [&](double t) {
    const double k = (t - t_b) / (t_b - t_a);
    const double tolerance = options_.contact_tolerance * spec_.loading.pressure(t);
    for (const FacePoint& f : faces) {
      fracture::RiemannSide plus = f.plus_b, minus = f.minus_b;  // velocities stay, tractions move
      plus.traction += k * (f.plus_b.traction - f.plus_a.traction);
      minus.traction += k * (f.minus_b.traction - f.minus_a.traction);
      const double opening = f.opening_b + k * (f.opening_b - f.opening_a);
      const Eigen::Vector2d open = state.open_traction(f.edge, t);
      const fracture::DebondedMode then = fracture::select_debonded_mode(plus, minus, open, friction, opening);
      if (!same_mode(then, f.now) &&
          fracture::mode_change_traction(plus, minus, f.damage, open, friction, f.now, then) > tolerance)
        return true;
    }
    return false;
  };
  if (grows_at(t_b)) return {t_b, JumpLimit::pending_growth};  // the tip-speed limit holds a request back
  const double step = 0.25 * options_.lead;
  double quiet = t_b;  // the last grid time without an event
  while (quiet < horizon) {
    const double next = std::min(quiet + step, horizon);
    if (grows_at(next)) return {std::min(horizon, quiet - options_.lead), JumpLimit::growth_ahead};
    if (mode_changes_at(next)) return {std::min(horizon, quiet - options_.lead), JumpLimit::contact_ahead};
    quiet = next;
  }
  return {horizon, limit};
}

QuietJumpPlanner::Landing QuietJumpPlanner::land(const sdg::ElastodynamicsRun& run) {
  if (!target_ || window_.size() < 2) throw std::logic_error("QuietJumpPlanner::land: no jump armed");
  const Sample& a = window_.front();
  const Sample& b = window_.back();
  if (b.time != run.final_time()) throw std::logic_error("QuietJumpPlanner::land: not the run that armed the jump");
  Landing l;
  l.from = b.time;
  l.to = *target_;
  std::vector<double> times;
  std::vector<const std::vector<double>*> fronts;
  for (const Sample& s : window_) times.push_back(s.time), fronts.push_back(&s.front.data());
  l.front = extrapolate_front(b.front.data(), fitted_rate(times, fronts), l.to - l.from);
  const double f = (l.to - l.from) / (b.time - a.time);
  const double work_ratio =
      pressure_integral(spec_.loading, l.from, l.to) / pressure_integral(spec_.loading, a.time, l.from);
  l.boundary_work = work_ratio * (b.wall_work - a.wall_work) + f * (b.other_work - a.other_work);
  cracks_.state().jump(a.points, l.from, l.to, work_ratio);
  ++jumps_;
  jumped_ += l.to - l.from;
  segment_start_ = l.to;
  window_.clear();
  target_.reset();
  return l;
}

}  // namespace sdgfrac
