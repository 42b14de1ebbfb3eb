// The simulation front object (see elastodynamics_run.hpp).
#include "sdgfrac/sdg/elastodynamics_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sdgfrac/sdg/predictor_corrector_solver.hpp"
#include "sdgfrac/sdg/simplex_quadrature.hpp"

namespace sdgfrac::sdg {

ElastodynamicsRun::ElastodynamicsRun(RunSetup setup)
    : setup_(std::move(setup)),
      mesh_(*setup_.mesh),
      medium_(ElasticMedium::from(setup_.material)),
      front_(setup_.order, setup_.mesh->triangle_count()),
      ledger_(setup_.mesh->edge_count()) {
  validate(setup_.material);
  TentSolverSetup ts;
  ts.mesh = &mesh_;
  ts.medium = medium_;
  ts.boundary = &setup_.boundary;
  ts.edge_model = setup_.edge_model;
  if (setup_.predictor_corrector && setup_.edge_model) {
    if (!setup_.edge_model->can_predict())
      throw std::invalid_argument("ElastodynamicsRun: predictor_corrector needs an edge model that can predict");
    solver_ = make_predictor_corrector_solver(setup_.order, ts);
  } else {
    solver_ = make_tent_solver(setup_.order, ts);
  }
  if (!setup_.initial_coefficients.empty()) {
    if (setup_.initial_coefficients.size() != front_.data().size())
      throw std::invalid_argument("ElastodynamicsRun: initial_coefficients has the wrong size");
    std::copy(setup_.initial_coefficients.begin(), setup_.initial_coefficients.end(), front_.coefficients(0));
  } else if (setup_.initial) {
    front_.project(mesh_, setup_.initial);
  }
  if (setup_.energy_audit) ledger_.start_audit(mesh_.edge_count(), mesh_.triangle_count());
}

double ElastodynamicsRun::numerical_dissipation() const {
  return ledger_.audit() ? ledger_.total_numerical_dissipation() : std::nan("");
}

double ElastodynamicsRun::interface_work() const {
  return ledger_.audit() ? ledger_.total_interface_work() : std::nan("");
}

namespace {

class RunCallback final : public TentSolveCallback {
 public:
  RunCallback(const TentSolver& solver, FrontSolution& front, EdgeLedger& ledger, std::function<void(double)> on_flat,
              const RunSetup& setup, double end_time)
      : solver_(solver),
        front_(front),
        ledger_(ledger),
        on_flat_(std::move(on_flat)),
        setup_(setup),
        end_time_(end_time),
        start_(std::chrono::steady_clock::now()) {}

  void solve(const Tent& tent) override {
    solver_.solve(tent, front_, &ledger_);
    if (setup_.after_tent) setup_.after_tent(tent, front_);
  }
  void flat_front(double t) override {
    on_flat_(t);
    if (setup_.stop_at_flat && t < end_time_ && setup_.stop_at_flat(t)) ended_by_rule_ = true;
  }
  bool keep_going() override {
    if (ended_by_rule_) return false;
    return setup_.keep_going ? setup_.keep_going() : true;
  }
  bool ended_by_rule() const { return ended_by_rule_; }
  void progress(double min_time, std::int64_t tents) override {
    if (!setup_.progress_line) return;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\rsdg: t = %.4e s of %.4e s (%5.1f%%), %lld tents, %.0f tents/s   ", min_time, end_time_,
                 100.0 * min_time / end_time_, static_cast<long long>(tents), wall > 0 ? tents / wall : 0.0);
    std::fflush(stderr);
  }

 private:
  const TentSolver& solver_;
  FrontSolution& front_;
  EdgeLedger& ledger_;
  std::function<void(double)> on_flat_;
  const RunSetup& setup_;
  double end_time_;
  std::chrono::steady_clock::time_point start_;
  bool ended_by_rule_ = false;
};

}  // namespace

PitchStatistics ElastodynamicsRun::run(double end_time, const std::vector<double>& flat_times,
                                       FlatFrontObserver* observer) {
  if (ran_) throw std::logic_error("ElastodynamicsRun::run: called twice");
  ran_ = true;
  {
    const FrontEnergy e0 = energy();
    history_.push_back({setup_.start_time, e0.kinetic, e0.strain, 0.0});
  }
  // Compatibility projections at the multiples of the interval (flat fronts of their own).
  std::vector<double> projection_times;
  if (setup_.compatibility_interval > 0)
    for (long k = static_cast<long>(std::floor(setup_.start_time / setup_.compatibility_interval)) + 1;
         k * setup_.compatibility_interval < end_time * (1 - 1e-12); ++k)
      projection_times.push_back(static_cast<double>(k) * setup_.compatibility_interval);
  std::vector<double> flats = flat_times;
  flats.insert(flats.end(), projection_times.begin(), projection_times.end());
  std::sort(flats.begin(), flats.end());
  flats.erase(std::unique(flats.begin(), flats.end()), flats.end());
  PitchOptions options;
  options.wave_speed = medium_.dilatational_speed();
  options.safety = setup_.safety;
  options.end_time = end_time;
  options.flat_times = flats;
  options.threads = setup_.threads;
  options.start_time = setup_.start_time;
  double last_flat = setup_.start_time;
  RunCallback callback(
      *solver_, front_, ledger_,
      [&](double t) {
        last_flat = t;
        if (std::binary_search(projection_times.begin(), projection_times.end(), t)) project_compatible();
        const FrontEnergy e = energy();
        history_.push_back({t, e.kinetic, e.strain, boundary_work(), projected_energy_});
        if (observer) observer->flat_front(*this, t);
      },
      setup_, end_time);
  const PitchStatistics stats = advance_front(mesh_, options, callback);
  if (setup_.progress_line) std::fprintf(stderr, "\n");
  ended_by_rule_ = callback.ended_by_rule();
  stopped_ = last_flat < end_time && !ended_by_rule_;
  final_time_ = last_flat;
  return stats;
}

void ElastodynamicsRun::project_compatible() {
  const EdgeTargetModel* model = setup_.edge_model;
  std::vector<char> free = free_face_flags(
      mesh_, setup_.boundary,
      model ? std::function<bool(int)>([model](int e) { return model->overrides(e); }) : std::function<bool(int)>());
  if (!projection_ || projection_->free_faces() != free) {  // a new crack set: factorise anew
    projection_ =
        std::make_unique<CompatibilityProjection>(mesh_, medium_, setup_.order, setup_.boundary, std::move(free));
    ++projection_factorisations_;
  }
  projected_energy_ += projection_->apply(front_);
  ++projection_count_;
}

std::vector<State> ElastodynamicsRun::cell_averages() const {
  const SimplexQuadrature rule = triangle_quadrature(order());
  std::vector<State> out(mesh_.triangle_count(), State::Zero());
  for (std::size_t t = 0; t < out.size(); ++t)
    for (std::size_t q = 0; q < rule.points.size(); ++q)
      out[t] += rule.weights[q] * front_.evaluate(static_cast<int>(t), rule.points[q].head<3>());
  return out;
}

FrontEnergy ElastodynamicsRun::energy() const {
  const SimplexQuadrature rule = triangle_quadrature(2 * order());
  FrontEnergy e;
  for (std::size_t t = 0; t < mesh_.triangle_count(); ++t) {
    const double area = triangle_area(mesh_, static_cast<int>(t));
    double kin = 0, strain = 0;
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const State s = front_.evaluate(static_cast<int>(t), rule.points[q].head<3>());
      kin += rule.weights[q] * medium_.kinetic_energy_density(s);
      strain += rule.weights[q] * medium_.strain_energy_density(s);
    }
    e.kinetic += area * kin;
    e.strain += area * strain;
  }
  return e;
}

double ElastodynamicsRun::energy_norm_error(const std::function<State(const mesh::Point&, double)>& exact,
                                            double time) const {
  const SimplexQuadrature rule = triangle_quadrature(2 * order() + 4);
  double sum = 0;
  for (std::size_t t = 0; t < mesh_.triangle_count(); ++t) {
    const auto& tri = mesh_.triangles[t];
    const double area = triangle_area(mesh_, static_cast<int>(t));
    double local = 0;
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const Eigen::Vector3d l = rule.points[q].head<3>();
      const mesh::Point x =
          l[0] * mesh_.vertices[tri[0]] + l[1] * mesh_.vertices[tri[1]] + l[2] * mesh_.vertices[tri[2]];
      local += rule.weights[q] * 2 * medium_.energy_density(front_.evaluate(static_cast<int>(t), l) - exact(x, time));
    }
    sum += area * local;
  }
  return std::sqrt(sum);
}

double ElastodynamicsRun::energy_norm(const std::function<State(const mesh::Point&, double)>& field,
                                      double time) const {
  const SimplexQuadrature rule = triangle_quadrature(2 * order() + 4);
  double sum = 0;
  for (std::size_t t = 0; t < mesh_.triangle_count(); ++t) {
    const auto& tri = mesh_.triangles[t];
    double local = 0;
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const Eigen::Vector3d l = rule.points[q].head<3>();
      const mesh::Point x =
          l[0] * mesh_.vertices[tri[0]] + l[1] * mesh_.vertices[tri[1]] + l[2] * mesh_.vertices[tri[2]];
      local += rule.weights[q] * 2 * medium_.energy_density(field(x, time));
    }
    sum += triangle_area(mesh_, static_cast<int>(t)) * local;
  }
  return std::sqrt(sum);
}

}  // namespace sdgfrac::sdg
