// The tent solve (docs/formulation.md): strong-form spacetime DG on every
// tetrahedron of a tent, coupled through the Riemann targets of the vertical
// facets inside the tent, solved together as one linear system.
#include "sdgfrac/sdg/tent_solver.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/sdg/affine_target.hpp"
#include "sdgfrac/sdg/edge_frame.hpp"
#include "sdgfrac/sdg/reference_tetrahedron.hpp"
#include "sdgfrac/sdg/tent_system.hpp"

namespace sdgfrac::sdg {

void EdgeTargetModel::predict(const EdgeSweep&) {
  throw std::logic_error("EdgeTargetModel: this model cannot predict (no predictor-corrector)");
}

void EdgeTargetModel::correct(const EdgeSweep&) {
  throw std::logic_error("EdgeTargetModel: this model cannot correct (no predictor-corrector)");
}

void EdgeTargetModel::report(SweepReport report, const EdgeSweep& sweep) {
  switch (report) {
    case SweepReport::advance: advance(sweep); break;
    case SweepReport::predict: predict(sweep); break;
    case SweepReport::correct: correct(sweep); break;
  }
}

double EdgeLedger::total_boundary_work() const {
  double sum = 0;
  for (double w : boundary_work) sum += w;
  return sum;
}

void EdgeLedger::start_audit(std::size_t edges, std::size_t triangles) {
  inflow_dissipation.assign(triangles, 0.0);
  facet_dissipation.assign(edges, 0.0);
  interface_work.assign(edges, 0.0);
}

double EdgeLedger::total_numerical_dissipation() const {
  double sum = 0;
  for (double d : inflow_dissipation) sum += d;
  for (double d : facet_dissipation) sum += d;
  return sum;
}

double EdgeLedger::total_interface_work() const {
  double sum = 0;
  for (double w : interface_work) sum += w;
  return sum;
}

namespace {

// The phases of a tent solve are inlined into solve(), as when they were one
// function: the same code, so the same floating-point contractions and the
// same numbers.
#define INLINE_PHASE [[gnu::always_inline]] inline

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector8 = Eigen::Matrix<double, 8, 1>;
using Affine = Eigen::Matrix<double, 6, 8>;  ///< (s*, v*+, v*-) against (s+, v+, s-, v-)

enum class FacetKind { bonded, pressurised, boundary_traction, boundary_absorbing, model };

/// The frame of an edge (edge_frame.hpp) with the impedance in global components.
struct FacetFrame : EdgeFrame {
  Eigen::Matrix2d zg;  ///< R diag(Z) R^T
};

FacetFrame edge_frame(const mesh::Mesh& mesh, int e, const Eigen::Vector2d& z) {
  FacetFrame f;  // assigned, not brace-initialised: that form changed the contractions of zg
  static_cast<EdgeFrame&>(f) = sdg::edge_frame(mesh, e);
  f.zg = f.R * z.asDiagonal() * f.R.transpose();
  return f;
}

template <int P>
class TentKernel final : public TentSolver {
  using Ref = ReferenceTetrahedron<P>;
  static constexpr int nb = Ref::nb, nf = Ref::nf, nd = 5 * nb;
  using System = TentSystem<nd, nf>;
  using Characteristic = typename System::Characteristic;

 public:
  explicit TentKernel(const TentSolverSetup& setup)
      : ref_(Ref::get()),
        mesh_(*setup.mesh),
        medium_(setup.medium),
        bc_(*setup.boundary),
        model_(setup.edge_model),
        view_(setup.damage_view),
        report_(setup.report),
        dense_(setup.dense_reference) {
    a_ = medium_.time_matrix();
    z_ = medium_.impedance();
    // Edge frames and the (constant) affine maps of the default targets.
    frames_.resize(mesh_.edge_count());
    default_jacobian_.resize(mesh_.edge_count());
    default_facets_.resize(mesh_.edge_count());
    for (std::size_t e = 0; e < mesh_.edge_count(); ++e) {
      frames_[e] = edge_frame(mesh_, static_cast<int>(e), z_);
      Facet f;
      f.edge = static_cast<int>(e);
      f.kind = default_kind(f.edge);
      f.frame = frames_[e];
      EdgePoint at;
      at.edge = f.edge;
      at.x = 0.5 * (mesh_.vertices[mesh_.edges[e].vertices[0]] + mesh_.vertices[mesh_.edges[e].vertices[1]]);
      Vector6 offset;
      global_affine(f, at, default_jacobian_[e], offset);
      for (int side = 0; side < 2; ++side) {
        f.plus = side == 0;
        const FluxMatrix phin =
            flux({f.plus ? f.frame.n.x() : -f.frame.n.x(), f.plus ? f.frame.n.y() : -f.frame.n.y(), 0.0});
        default_facets_[e][side] = constant_facet(f, default_jacobian_[e], phin);
      }
    }
  }

  int order() const override { return P; }

  void solve(const Tent& tent, FrontSolution& front, EdgeLedger* ledger) const override;

 private:
  struct Geometry;
  struct Facet;
  using Block = typename System::Block;
  using Vector = typename System::Vector;
  // The phases of solve(), in order.
  /// Tetrahedron k of the tent: its vertices, gradients and classified vertical facets.
  INLINE_PHASE void build_geometry(const Tent& tent, int k, Geometry& g, System& system) const;
  INLINE_PHASE void assemble_volume(const Geometry& g, Block& diag) const;
  INLINE_PHASE void assemble_inflow(const Geometry& g, const FrontSolution& front, Block& diag, Vector& rhs) const;
  /// Vertical facet j of tetrahedron k: one of the three kinds below.
  INLINE_PHASE void assemble_facet(const Geometry& g, int k, int j, System& system) const;
  INLINE_PHASE void assemble_curved_facet(const Geometry& g, const Facet& f, const FluxMatrix& phin, Block& diag,
                                          Vector& rhs) const;
  INLINE_PHASE void assemble_constant_facet(const Geometry& g, const Facet& f, int k, int j, const FluxMatrix& phin,
                                            System& system) const;
  INLINE_PHASE void assemble_model_facet(const Geometry& g, const Facet& f, int k, int j, const FluxMatrix& phin,
                                         System& system) const;
  INLINE_PHASE void write_top(const std::vector<Geometry>& geo, const System& system, FrontSolution& front) const;
  /// The energy audit of a solved tent (EdgeLedger), from the front still holding the tent's inflow.
  void audit_energy(const std::vector<Geometry>& geo, const System& system, const FrontSolution& front,
                    EdgeLedger& ledger) const;
  INLINE_PHASE void add_boundary_work(const std::vector<Geometry>& geo, const System& system, EdgeLedger& ledger) const;
  /// Hands the model what this tent did on each of its edges (EdgeTargetModel::advance).
  INLINE_PHASE void report_sweeps(const Tent& tent, const std::vector<Geometry>& geo, const System& system) const;
  INLINE_PHASE EdgeSweep edge_sweep(const Tent& tent, const Geometry& g, const Facet& f, const Vector& plus_side,
                                    const Vector& minus_side) const;
  struct Facet {
    int face = -1;  ///< 2 (edge VA) or 1 (edge VB)
    int edge = -1;
    bool plus = true;    ///< this tetrahedron is the edge's side +
    int neighbour = -1;  ///< local index of the tetrahedron across, -1 on the boundary
    FacetKind kind = FacetKind::bonded;
    FacetFrame frame;
    double area = 0;  ///< |f| = |edge| (t_top - t_bottom) / 2
  };
  /// The parts of assemble_constant_facet() that depend on the edge and the
  /// side only, per unit facet area: own - Phi(n_out), and the across
  /// operator factored as E F^T (factor_across()). Constant for the default
  /// targets, so computed once per edge and side (the same functions, so the
  /// same numbers as when they were evaluated in every tent).
  struct ConstantFacet {
    FluxMatrix jump;  ///< own - Phi(n_out)
    Eigen::Matrix<double, 5, 4> e;
    Characteristic ft;
    int rank = 0;
  };
  ConstantFacet constant_facet(const Facet& f, const Affine& jac, const FluxMatrix& phin) const {
    ConstantFacet c;
    Vector6 offset = Vector6::Zero();
    FluxMatrix own;
    Eigen::Matrix<double, 5, 4> nbr;
    State data;
    facet_operators(f, jac, offset, own, nbr, data);
    c.jump = own - phin;
    c.rank = factor_across(f, nbr, c.e, c.ft);
    return c;
  }
  /// Facet operators of an overridden edge at one quadrature point (facet_operators()).
  struct ModelPoint {
    FluxMatrix own;
    Eigen::Matrix<double, 5, 4> across;
    State data;
  };
  struct Geometry {
    int triangle = -1, r = 0;             ///< V = triangles[triangle][r]
    std::array<Eigen::Vector3d, 4> p;     ///< P0..P3 in (x, y, t)
    double det = 0;                       ///< 6 |K|
    std::array<Eigen::Vector3d, 4> grad;  ///< grad lambda_k
    std::array<Facet, 2> facets;          ///< [0]: face 2 (VA), [1]: face 1 (VB)
  };

  FacetKind kind_of(int e) const {
    if (mesh_.edges[e].triangles[1] >= 0 && model_ && model_->overrides(e)) return FacetKind::model;
    return default_kind(e);
  }
  FacetKind default_kind(int e) const {
    const auto& ed = mesh_.edges[e];
    if (ed.triangles[1] < 0)
      return bc_.on(ed.tag).kind == BoundaryKind::absorbing ? FacetKind::boundary_absorbing
                                                            : FacetKind::boundary_traction;
    if (ed.tag == mesh::EdgeTag::perforation && bc_.perforation == PerforationFaces::pressurised)
      return FacetKind::pressurised;
    return FacetKind::bonded;
  }

  /// Targets (s*, v*+, v*-) in the local frame.
  RiemannTarget local_target(const Facet& f, const EdgePoint& at, const RiemannSide& plus,
                             const RiemannSide& minus) const {
    RiemannTarget t;
    switch (f.kind) {
      case FacetKind::bonded:
        t = bonded_target(plus, minus);  // eq. (3)
        break;
      case FacetKind::pressurised: {
        const double p = bc_.perforation_pressure ? bc_.perforation_pressure(at.t) : 0.0;
        t = separation_target(plus, minus, pressurised_face_traction(p));  // eq. (4), S = -p n
        break;
      }
      case FacetKind::boundary_traction: {
        const BoundaryCondition& bc = bc_.on(mesh_.edges[f.edge].tag);
        const Eigen::Vector2d s = bc.traction ? bc.traction(at.x, at.t, f.frame.n) : Eigen::Vector2d::Zero();
        t = boundary_traction_target(plus, f.frame.R.transpose() * s);  // eq. (4), one side
        break;
      }
      case FacetKind::boundary_absorbing: {
        const BoundaryCondition& bc = bc_.on(mesh_.edges[f.edge].tag);
        const State ext = bc.exterior ? bc.exterior(at.x, at.t) : State::Zero();
        RiemannSide exterior{f.frame.R.transpose() * traction(ext, f.frame.n), f.frame.R.transpose() * velocity(ext),
                             z_};
        t = boundary_absorbing_target(plus, exterior);  // eq. (3) against the exterior state
        break;
      }
      case FacetKind::model: t = model_->target(at, plus, minus, view_); break;
    }
    return t;
  }

  /// The affine map of the targets in global components: the model's own
  /// (closed form for crack edges), or identified by probing local_target().
  void global_affine(const Facet& f, const EdgePoint& at, Affine& jac, Vector6& offset) const {
    const AffineTarget local =
        f.kind == FacetKind::model
            ? model_->affine_target(at, z_, view_)
            : probe_affine(
                  [&](const RiemannSide& plus, const RiemannSide& minus) { return local_target(f, at, plus, minus); },
                  z_);
    to_global(local, f.frame.R, jac, offset);
  }

  /// jac = diag(R, R, R) J diag(R, R, R, R)^T and offset = diag(R, R, R) y0, block by block.
  static void to_global(const AffineTarget& local, const Eigen::Matrix2d& R, Affine& jac, Vector6& offset) {
    for (int a = 0; a < 3; ++a) {
      offset.template segment<2>(2 * a) = R * local.offset.template segment<2>(2 * a);
      for (int b = 0; b < 4; ++b)
        jac.template block<2, 2>(2 * a, 2 * b) = R * local.jacobian.template block<2, 2>(2 * a, 2 * b) * R.transpose();
    }
  }

  /// Only the offset of the affine map (the targets at zero traces), global components.
  Vector6 global_offset(const Facet& f, const EdgePoint& at) const {
    const RiemannSide zero{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), z_};
    const RiemannTarget y0 = local_target(f, at, zero, zero);
    Vector6 out;
    out.template segment<2>(0).noalias() = f.frame.R * y0.traction;
    out.template segment<2>(2).noalias() = f.frame.R * y0.velocity_plus;
    out.template segment<2>(4).noalias() = f.frame.R * y0.velocity_minus;
    return out;
  }

  /// The affine map of a facet at a point: the precomputed constant one of
  /// the default targets, or probed from the model.
  void facet_affine(const Facet& f, const EdgePoint& at, Affine& jac, Vector6& offset) const {
    if (f.kind == FacetKind::model) {
      global_affine(f, at, jac, offset);
    } else {
      jac = default_jacobian_[f.edge];
      offset = has_data(f.kind) ? global_offset(f, at) : Vector6::Zero();
    }
  }

  /// The data part of facet_operators() alone: G applied to the offset.
  static State facet_data(const Facet& f, const Vector6& offset) {
    const double nx = f.frame.n.x(), ny = f.frame.n.y();
    const int vrow = f.plus ? 2 : 4;
    const double sgn = f.plus ? 1.0 : -1.0;  // outward normal = sgn n
    const double v0 = offset[vrow], v1 = offset[vrow + 1];
    State data;
    data << -sgn * nx * v0, -sgn * ny * v1, -sgn * 0.5 * (ny * v0 + nx * v1), -sgn * offset[0], -sgn * offset[1];
    return data;
  }

  /// Facet operators for this tetrahedron's side: own (5x5 on q_K), across
  /// (5x4 on the neighbour's trace (sigma n, v)) and data (5) such that
  /// F_hat = own q_K + across tr(q_nb) + data.
  void facet_operators(const Facet& f, const Affine& jac, const Vector6& offset, FluxMatrix& own,
                       Eigen::Matrix<double, 5, 4>& across, State& data) const {
    // F_hat = G (s*, v*) with G = [gs gv]: gs = -s* into rows (3, 4), gv =
    // -sym(v* ⊗ n) into rows (0, 1, 2); written out (most entries of G are zero).
    const double nx = f.frame.n.x(), ny = f.frame.n.y();
    const int own_col = f.plus ? 0 : 4, nb_col = f.plus ? 4 : 0, vrow = f.plus ? 2 : 4;
    const double sgn = f.plus ? 1.0 : -1.0;  // outward normal = sgn n
    auto g_times = [&](auto&& s0, auto&& s1, auto&& v0, auto&& v1, auto&& out) {
      out(0) = -sgn * nx * v0;
      out(1) = -sgn * ny * v1;
      out(2) = -sgn * 0.5 * (ny * v0 + nx * v1);
      out(3) = -sgn * s0;
      out(4) = -sgn * s1;
    };
    // M = G J restricted to a side's 4 trace columns (sigma n, v).
    Eigen::Matrix<double, 5, 4> m_own;
    for (int c = 0; c < 4; ++c) {
      g_times(jac(0, own_col + c), jac(1, own_col + c), jac(vrow, own_col + c), jac(vrow + 1, own_col + c),
              [&](int r) -> double& { return m_own(r, c); });
      g_times(jac(0, nb_col + c), jac(1, nb_col + c), jac(vrow, nb_col + c), jac(vrow + 1, nb_col + c),
              [&](int r) -> double& { return across(r, c); });
    }
    data = facet_data(f, offset);
    // own = M tr, tr: q -> (sigma n, v) = (nx sxx + ny sxy, nx sxy + ny syy, vx, vy).
    for (int r = 0; r < 5; ++r) {
      own(r, 0) = m_own(r, 0) * nx;
      own(r, 1) = m_own(r, 1) * ny;
      own(r, 2) = m_own(r, 0) * ny + m_own(r, 1) * nx;
      own(r, 3) = m_own(r, 2);
      own(r, 4) = m_own(r, 3);
    }
  }

  EdgePoint point_on(const Geometry& g, const Facet& f, const Eigen::Vector4d& l) const {
    EdgePoint at;
    at.edge = f.edge;
    Eigen::Vector3d X = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) X += l[i] * g.p[i];
    at.x = X.head<2>();
    at.t = X[2];
    const double sigma = f.face == 2 ? l[1] : l[2];  // fraction of the way from V to the far vertex
    const int v = mesh_.triangles[g.triangle][g.r];
    at.s = mesh_.edges[f.edge].vertices[0] == v ? sigma : 1 - sigma;
    return at;
  }

  bool has_data(FacetKind k) const { return k != FacetKind::bonded; }

  /// A traction facet standing in for a curved boundary (BoundaryCondition::true_normal).
  bool curved(const Facet& f) const {
    return f.kind == FacetKind::boundary_traction && static_cast<bool>(bc_.on(mesh_.edges[f.edge].tag).true_normal);
  }
  /// Targets of a curved-boundary facet as an affine map of the full interior
  /// state q: (s*, v*) = map q + offset, s* = the curved_boundary_traction,
  /// v* = v + Z^-1 (s* - sigma n) (eq. (4b) for one side).
  void curved_targets(const Facet& f, const EdgePoint& at, Eigen::Matrix<double, 4, 5>& map,
                      Eigen::Vector4d& offset) const {
    const BoundaryCondition& bc = bc_.on(mesh_.edges[f.edge].tag);
    const Eigen::Vector2d c = bc.true_normal(at.x);
    const Eigen::Vector2d load = bc.traction ? bc.traction(at.x, at.t, c) : Eigen::Vector2d::Zero();
    const CurvedBoundaryTraction ct = curved_boundary_traction(f.frame.n, c, load);
    const Eigen::Matrix2d zinv = f.frame.R * z_.cwiseInverse().asDiagonal() * f.frame.R.transpose();
    const Eigen::Vector2d& n = f.frame.n;
    Eigen::Matrix<double, 2, 3> traction_map;  // sigma -> sigma n
    traction_map << n.x(), 0, n.y(), 0, n.y(), n.x();
    map.setZero();
    map.template block<2, 3>(0, 0) = ct.stress_map;
    map.template block<2, 3>(2, 0) = zinv * (ct.stress_map - traction_map);
    map.template block<2, 2>(2, 3).setIdentity();
    offset << ct.offset, zinv * ct.offset;
  }
  /// F_hat = own q + data on a curved-boundary facet (this side is +).
  void curved_operators(const Facet& f, const EdgePoint& at, FluxMatrix& own, State& data) const {
    Eigen::Matrix<double, 4, 5> map;
    Eigen::Vector4d offset;
    curved_targets(f, at, map, offset);
    const double nx = f.frame.n.x(), ny = f.frame.n.y();
    own.row(0) = -nx * map.row(2);  // -sym(v* ⊗ n)
    own.row(1) = -ny * map.row(3);
    own.row(2) = -0.5 * (ny * map.row(2) + nx * map.row(3));
    own.row(3) = -map.row(0);  // -s*
    own.row(4) = -map.row(1);
    data << -nx * offset[2], -ny * offset[3], -0.5 * (ny * offset[2] + nx * offset[3]), -offset[0], -offset[1];
  }
  /// (s*, v*+, v*-) of a boundary facet from the interior state at a point.
  Vector6 boundary_targets(const Facet& f, const EdgePoint& at, const State& q) const {
    Vector6 y;
    if (curved(f)) {
      Eigen::Matrix<double, 4, 5> map;
      Eigen::Vector4d offset;
      curved_targets(f, at, map, offset);
      y.template head<4>() = map * q + offset;
    } else {
      Affine jac;
      Vector6 offset;
      facet_affine(f, at, jac, offset);
      Vector8 x = Vector8::Zero();
      x << traction(q, f.frame.n), velocity(q), Eigen::Vector4d::Zero();
      y = jac * x + offset;
    }
    y.template segment<2>(4) = y.template segment<2>(2);  // one velocity on the boundary
    return y;
  }

  /// Phi(N) = N_t A + (the N_x, N_y parts of F_x, F_y) (ElasticMedium::flux_matrix, with A kept).
  FluxMatrix flux(const Eigen::Vector3d& N) const {
    FluxMatrix phi;
    set_flux(phi, 0, 0, N[0], N[1], N[2]);
    return phi;
  }
  /// Writes Phi((nx, ny, nt)) into the 5 x 5 block of m at (row, col).
  template <class M>
  void set_flux(M& m, int row, int col, double nx, double ny, double nt) const {
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 5; ++c) m(row + r, col + c) = nt * a_(r, c);
    m(row + 0, col + 3) -= nx;  // - sym(v ⊗ n)
    m(row + 1, col + 4) -= ny;
    m(row + 2, col + 3) -= 0.5 * ny;
    m(row + 2, col + 4) -= 0.5 * nx;
    m(row + 3, col + 0) -= nx;  // - sigma n
    m(row + 3, col + 2) -= ny;
    m(row + 4, col + 2) -= nx;
    m(row + 4, col + 1) -= ny;
  }

  /// The trace map q -> (sigma n, v) of an edge.
  static Characteristic trace_map(const Eigen::Vector2d& n) {
    Characteristic tr = Characteristic::Zero();
    tr(0, 0) = n.x(), tr(0, 2) = n.y(), tr(1, 2) = n.x(), tr(1, 1) = n.y();
    tr(2, 3) = 1, tr(3, 4) = 1;
    return tr;
  }

  /// How an across-operator E4 tr(q) (5x4 on the neighbour's (sigma n, v))
  /// sees the neighbour: 0 when it vanishes (separation), +-1 when only
  /// through the characteristic s + sign Z v (E4's velocity columns are its
  /// traction columns times sign Z: bonded (3), and every target of a crack
  /// point, which hears the other side through the characteristic it sends
  /// into the edge), 2 otherwise.
  int characteristic_sign(const Facet& f, const Eigen::Matrix<double, 5, 4>& e4) const {
    const double scale = e4.cwiseAbs().maxCoeff();
    if (scale == 0) return 0;
    for (int sign : {1, -1}) {
      const Eigen::Matrix<double, 5, 2> ev = e4.leftCols<2>() * (sign * f.frame.zg);
      if ((ev - e4.rightCols<2>()).cwiseAbs().maxCoeff() <= 1e-12 * scale * z_[0]) return sign;
    }
    return 2;
  }

  /// F^T of the rank-2 characteristic s + sign Z v (rows 0, 1), global components.
  Characteristic characteristic_rows(const Facet& f, int sign) const {
    const Characteristic tr = trace_map(f.frame.n);
    Characteristic ft = Characteristic::Zero();
    ft.template topRows<2>() = tr.template topRows<2>() + sign * f.frame.zg * tr.template bottomRows<2>();
    return ft;
  }

  /// Factors a constant across-operator E4 tr(q) as E F^T q with the fewest
  /// characteristics: r = 2 (characteristic_sign +-1), r = 0 when it
  /// vanishes, else r = 4 (F^T = tr).
  int factor_across(const Facet& f, const Eigen::Matrix<double, 5, 4>& e4, Eigen::Matrix<double, 5, 4>& e,
                    Characteristic& ft) const {
    const int sign = characteristic_sign(f, e4);
    if (sign == 0) return 0;
    if (sign == 2) {
      e = e4;
      ft = trace_map(f.frame.n);
      return 4;
    }
    e.setZero();
    e.leftCols<2>() = e4.leftCols<2>();
    ft = characteristic_rows(f, sign);
    return 2;
  }

  const Ref& ref_;
  const mesh::Mesh& mesh_;
  ElasticMedium medium_;
  const BoundaryConditions& bc_;
  EdgeTargetModel* model_;
  DamageView view_;
  SweepReport report_;
  bool dense_;
  FluxMatrix a_;  ///< A, the time matrix
  Eigen::Vector2d z_;
  std::vector<FacetFrame> frames_;
  std::vector<Affine> default_jacobian_;
  std::vector<std::array<ConstantFacet, 2>> default_facets_;  ///< per edge: side +, side -
};

template <int P>
void TentKernel<P>::audit_energy(const std::vector<Geometry>& geo, const System& system, const FrontSolution& front,
                                 EdgeLedger& ledger) const {
  FluxMatrix w = FluxMatrix::Identity();  // energy = 1/2 q . W A q: the shear stress counts twice
  w(2, 2) = 2;
  for (std::size_t k = 0; k < geo.size(); ++k) {
    const Geometry& g = geo[k];
    const auto& c = system.solution(static_cast<int>(k));
    // Inflow face: -1/2 int [q] . W Phi(N_out) [q], [q] = q - q_below (>= 0 on a causal face).
    const FluxMatrix wphi = w * flux(-0.5 * g.det * g.grad[3]);
    const double* below = front.coefficients(g.triangle);
    const auto& ff3 = ref_.face_functions[3];
    std::array<State, nf> jump;
    for (int l = 0; l < nf; ++l)
      jump[l] = c.template segment<5>(5 * ff3[l]) - Eigen::Map<const State>(below + 5 * ref_.bottom_to_mesh[g.r][l]);
    double inflow = 0;
    for (int l = 0; l < nf; ++l)
      for (int m = 0; m < nf; ++m) inflow += ref_.face_mass(l, m) * jump[l].dot(wphi * jump[m]);
    ledger.inflow_dissipation[g.triangle] -= 0.5 * inflow;
    // Vertical facets, once per edge (from side +; the boundary's only side is +).
    for (const Facet& f : g.facets) {
      const bool boundary = mesh_.edges[f.edge].triangles[1] < 0;
      if (!f.plus || (!boundary && f.neighbour < 0)) continue;
      const auto& rule = ref_.face_rules[f.face];
      const auto& ffk = ref_.face_functions[f.face];
      const auto& ffn = ref_.face_functions[f.face == 2 ? 1 : 2];
      double dissipation = 0, work = 0;
      Affine jac;
      Vector6 offset;
      for (std::size_t q = 0; q < rule.points.size(); ++q) {
        State plus = State::Zero(), minus = State::Zero();
        for (int l = 0; l < nf; ++l) plus += rule.face_basis(l, q) * c.template segment<5>(5 * ffk[l]);
        if (!boundary)
          for (int m = 0; m < nf; ++m)
            minus += rule.face_basis(m, q) * system.solution(f.neighbour).template segment<5>(5 * ffn[m]);
        Vector8 x = Vector8::Zero();
        x.template segment<2>(0) = traction(plus, f.frame.n);
        x.template segment<2>(2) = velocity(plus);
        if (!boundary) {
          x.template segment<2>(4) = traction(minus, f.frame.n);
          x.template segment<2>(6) = velocity(minus);
        }
        const EdgePoint at = point_on(g, f, rule.points[q]);
        Vector6 y;
        if (boundary) {
          y = boundary_targets(f, at, plus);
        } else {
          facet_affine(f, at, jac, offset);
          y = jac * x + offset;
        }
        const auto s = y.template segment<2>(0), vp = y.template segment<2>(2), vm = y.template segment<2>(4);
        double d =
            (s - x.template segment<2>(0)).dot(vp - x.template segment<2>(2));  // riemann.hpp's interface_dissipation
        if (!boundary) d -= (s - x.template segment<2>(4)).dot(vm - x.template segment<2>(6));
        const double wq = rule.weights[q] * f.area;
        dissipation += wq * d;
        if (!boundary) work += wq * s.dot(vm - vp);
      }
      ledger.facet_dissipation[f.edge] += dissipation;
      ledger.interface_work[f.edge] += work;
    }
  }
}

// The phases of a tent solve, in order (solve() below): geometry, then per
// tetrahedron the volume, inflow and vertical-facet terms, the solve, the new
// front, and the bookkeeping (energy audit, boundary work, interface sweeps).

template <int P>
void TentKernel<P>::solve(const Tent& tent, FrontSolution& front, EdgeLedger* ledger) const {
  const int n = static_cast<int>(tent.triangles.size());
  if (!(tent.t_top - tent.t_bottom > 0)) throw std::logic_error("tent: non-positive height");

  thread_local std::vector<Geometry> geo;
  thread_local System system;
  geo.resize(n);
  system.reset(n);
  for (int k = 0; k < n; ++k) build_geometry(tent, k, geo[k], system);

  for (int k = 0; k < n; ++k) {
    const Geometry& g = geo[k];
    system.rhs(k).setZero();  // (the volume term writes every block of the diagonal)
    assemble_volume(g, system.diagonal(k));
    assemble_inflow(g, front, system.diagonal(k), system.rhs(k));
    for (int j = 0; j < 2; ++j) assemble_facet(g, k, j, system);
  }

  if (dense_)
    system.solve_dense();
  else
    system.solve();
  if (ledger && ledger->audit()) audit_energy(geo, system, front, *ledger);  // before the front is overwritten

  write_top(geo, system, front);
  if (ledger) add_boundary_work(geo, system, *ledger);
  if (model_) report_sweeps(tent, geo, system);
}

template <int P>
void TentKernel<P>::build_geometry(const Tent& tent, int k, Geometry& g, System& system) const {
  const int v = tent.vertex;
  auto time_of = [&](int w) {
    for (std::size_t i = 0; i < tent.neighbours.size(); ++i)
      if (tent.neighbours[i] == w) return tent.neighbour_times[i];
    throw std::logic_error("tent: vertex " + std::to_string(w) + " is not a neighbour of " + std::to_string(v));
  };
  g.triangle = tent.triangles[k];
  const auto& tri = mesh_.triangles[g.triangle];
  g.r = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
  const int a = tri[(g.r + 1) % 3], b = tri[(g.r + 2) % 3];
  const mesh::Point& xv = mesh_.vertices[v];
  g.p[0] << xv, tent.t_bottom;
  g.p[1] << mesh_.vertices[a], time_of(a);
  g.p[2] << mesh_.vertices[b], time_of(b);
  g.p[3] << xv, tent.t_top;
  Eigen::Matrix3d jac;
  jac << g.p[1] - g.p[0], g.p[2] - g.p[0], g.p[3] - g.p[0];
  g.det = jac.determinant();
  if (!(g.det > 0)) throw std::logic_error("tent: degenerate or inverted tetrahedron");
  const Eigen::Matrix3d inv = jac.inverse();
  for (int m = 0; m < 3; ++m) g.grad[m + 1] = inv.row(m).transpose();
  g.grad[0] = -(g.grad[1] + g.grad[2] + g.grad[3]);
  const std::array<int, 2> faces{2, 1};
  const std::array<int, 2> edges{mesh_.triangle_edges[g.triangle][(g.r + 2) % 3],   // VA, opposite B
                                 mesh_.triangle_edges[g.triangle][(g.r + 1) % 3]};  // VB, opposite A
  const int n = static_cast<int>(tent.triangles.size());
  for (int j = 0; j < 2; ++j) {
    Facet& f = g.facets[j];
    f.face = faces[j];
    f.edge = edges[j];
    const auto& ed = mesh_.edges[f.edge];
    f.plus = ed.triangles[0] == g.triangle;
    f.kind = kind_of(f.edge);
    f.frame = frames_[f.edge];
    f.area = 0.5 * g.det * g.grad[f.face].norm();  // |a_k| = 3 |K| |grad lambda_k|
    f.neighbour = -1;
    const int other = f.plus ? ed.triangles[1] : ed.triangles[0];
    if (other >= 0)
      for (int m = 0; m < n; ++m)
        if (tent.triangles[m] == other) f.neighbour = m;
    system.set_neighbour(k, j, f.neighbour);
    if (ed.triangles[1] >= 0 && f.neighbour < 0) throw std::logic_error("tent: star is missing a triangle");
  }
}

template <int P>
void TentKernel<P>::assemble_volume(const Geometry& g, Block& diag) const {
  const double volume = g.det / 6.0;
  // Volume term: int phi_i (A dq/dt + F_x dq/dx + F_y dq/dy).
  typename Ref::BasisMatrix cx = Ref::BasisMatrix::Zero(), cy = cx, ct = cx;
  for (int m = 0; m < 3; ++m) {
    cx += g.grad[m + 1].x() * ref_.derivative[m];
    cy += g.grad[m + 1].y() * ref_.derivative[m];
    ct += g.grad[m + 1].z() * ref_.derivative[m];
  }
  // c_x F_x + c_y F_y + c_t A = Phi((c_x, c_y, c_t)): Phi is linear in N.
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < nb; ++i) set_flux(diag, 5 * i, 5 * j, volume * cx(i, j), volume * cy(i, j), volume * ct(i, j));
}

template <int P>
void TentKernel<P>::assemble_inflow(const Geometry& g, const FrontSolution& front, Block& diag, Vector& rhs) const {
  // Inflow facet (face 3, the old front): int phi (F_N(q_below) - F_N(q)).
  const FluxMatrix phi3 = flux(-0.5 * g.det * g.grad[3]);
  const double* below = front.coefficients(g.triangle);
  const auto& ff3 = ref_.face_functions[3];
  for (int l = 0; l < nf; ++l) {
    State inflow = State::Zero();  // sum_m (psi_l, psi_m) q_below,m
    for (int m = 0; m < nf; ++m) {
      const double w = ref_.face_mass(l, m);
      diag.template block<5, 5>(5 * ff3[l], 5 * ff3[m]) -= w * phi3;
      inflow += w * Eigen::Map<const State>(below + 5 * ref_.bottom_to_mesh[g.r][m]);
    }
    rhs.template segment<5>(5 * ff3[l]) -= phi3 * inflow;
  }
}

template <int P>
void TentKernel<P>::assemble_facet(const Geometry& g, int k, int j, System& system) const {
  // Vertical facets: int phi (F_hat - F_N(q)), F_hat = (-sym(v* ⊗ n), -s*).
  const Facet& f = g.facets[j];
  const FluxMatrix phin = flux({f.plus ? f.frame.n.x() : -f.frame.n.x(), f.plus ? f.frame.n.y() : -f.frame.n.y(), 0.0});
  if (curved(f))
    assemble_curved_facet(g, f, phin, system.diagonal(k), system.rhs(k));
  else if (f.kind != FacetKind::model || model_->uniform_jacobian(f.edge, view_))
    assemble_constant_facet(g, f, k, j, phin, system);
  else
    assemble_model_facet(g, f, k, j, phin, system);
}

template <int P>
void TentKernel<P>::assemble_curved_facet(const Geometry& g, const Facet& f, const FluxMatrix& phin, Block& diag,
                                          Vector& rhs) const {
  // The targets depend on the full interior stress (its component along
  // the true wall) and on the point: quadrature of the facet operators.
  const auto& ffk = ref_.face_functions[f.face];
  const auto& rule = ref_.face_rules[f.face];
  const int nq = static_cast<int>(rule.points.size());
  FluxMatrix own;
  State data;
  for (int l = 0; l < nf; ++l)
    for (int m = 0; m < nf; ++m)
      diag.template block<5, 5>(5 * ffk[l], 5 * ffk[m]) -= f.area * ref_.face_mass(l, m) * phin;
  for (int q = 0; q < nq; ++q) {
    curved_operators(f, point_on(g, f, rule.points[q]), own, data);
    const double wq = rule.weights[q] * f.area;
    for (int l = 0; l < nf; ++l) {
      const double wl = wq * rule.face_basis(l, q);
      rhs.template segment<5>(5 * ffk[l]) -= wl * data;
      for (int m = 0; m < nf; ++m)
        diag.template block<5, 5>(5 * ffk[l], 5 * ffk[m]) += wl * rule.face_basis(m, q) * own;
    }
  }
}

template <int P>
void TentKernel<P>::assemble_constant_facet(const Geometry& g, const Facet& f, int k, int j, const FluxMatrix& phin,
                                            System& system) const {
  // Constant affine map along the facet (same impedances everywhere, or a
  // model that says so: a crack edge with one D and one mode at all its
  // points); data (loads, exterior states, the offset of the model's map)
  // vary and are integrated by quadrature.
  const auto& ffk = ref_.face_functions[f.face];
  const auto& ffn = ref_.face_functions[f.face == 2 ? 1 : 2];
  const auto& rule = ref_.face_rules[f.face];
  const int nq = static_cast<int>(rule.points.size());
  auto& diag = system.diagonal(k);
  auto& rhs = system.rhs(k);
  ConstantFacet model_facet;
  if (f.kind == FacetKind::model) {
    Vector6 offset;
    Affine model_jac;
    global_affine(f, point_on(g, f, rule.points[0]), model_jac, offset);
    model_facet = constant_facet(f, model_jac, phin);
  }
  const ConstantFacet& cf = f.kind == FacetKind::model ? model_facet : default_facets_[f.edge][f.plus ? 0 : 1];
  const FluxMatrix jump = f.area * cf.jump;
  for (int l = 0; l < nf; ++l)
    for (int m = 0; m < nf; ++m) diag.template block<5, 5>(5 * ffk[l], 5 * ffk[m]) += ref_.face_mass(l, m) * jump;
  if (f.neighbour >= 0) {
    const int rank = cf.rank;
    if (rank > 0) {
      auto& c = system.begin_coupling(k, j, f.neighbour, rank, cf.ft, ffn);
      const Eigen::Matrix<double, 5, 4> ea = f.area * cf.e;
      for (int l = 0; l < nf; ++l)
        for (int m = 0; m < nf; ++m) {
          const double w = ref_.face_mass(l, m);
          if (rank == 2)
            c.u.template block<5, 2>(5 * ffk[l], 2 * m) = w * ea.template leftCols<2>();
          else
            c.u.template block<5, 4>(5 * ffk[l], 4 * m) = w * ea;
        }
    }
  }
  State data;
  if (has_data(f.kind))
    for (int q = 0; q < nq; ++q) {
      data = facet_data(f, global_offset(f, point_on(g, f, rule.points[q])));
      for (int l = 0; l < nf; ++l)
        rhs.template segment<5>(5 * ffk[l]) -= rule.weights[q] * f.area * rule.face_basis(l, q) * data;
    }
}

template <int P>
void TentKernel<P>::assemble_model_facet(const Geometry& g, const Facet& f, int k, int j, const FluxMatrix& phin,
                                         System& system) const {
  const auto& ffk = ref_.face_functions[f.face];
  const auto& ffn = ref_.face_functions[f.face == 2 ? 1 : 2];
  const auto& rule = ref_.face_rules[f.face];
  const int nq = static_cast<int>(rule.points.size());
  auto& diag = system.diagonal(k);
  auto& rhs = system.rhs(k);
  for (int l = 0; l < nf; ++l)
    for (int m = 0; m < nf; ++m)
      diag.template block<5, 5>(5 * ffk[l], 5 * ffk[m]) -= f.area * ref_.face_mass(l, m) * phin;
  // The model's affine map at every quadrature point; the coupling has
  // rank 2 when every point hears the neighbour through the same
  // characteristic (always, for crack targets), so the tent keeps the
  // fixed-size capacitance blocks; rank 4 otherwise.
  thread_local std::vector<ModelPoint> points;
  points.resize(nq);
  Affine jac;
  Vector6 offset;
  int sign = 0;
  for (int q = 0; q < nq; ++q) {
    ModelPoint& pt = points[q];
    global_affine(f, point_on(g, f, rule.points[q]), jac, offset);
    facet_operators(f, jac, offset, pt.own, pt.across, pt.data);
    const int sq = characteristic_sign(f, pt.across);
    if (sq != 0) sign = (sign == 0 || sign == sq) ? sq : 2;
  }
  const int rank = sign == 0 ? 0 : (sign == 2 ? 4 : 2);
  auto* c = rank > 0 ? &system.begin_coupling(k, j, f.neighbour, rank,
                                              rank == 2 ? characteristic_rows(f, sign) : trace_map(f.frame.n), ffn)
                     : nullptr;
  for (int q = 0; q < nq; ++q) {
    const ModelPoint& pt = points[q];
    const double wq = rule.weights[q] * f.area;
    for (int l = 0; l < nf; ++l) {
      const double wl = wq * rule.face_basis(l, q);
      rhs.template segment<5>(5 * ffk[l]) -= wl * pt.data;
      for (int m = 0; m < nf; ++m) {
        const double w = wl * rule.face_basis(m, q);
        diag.template block<5, 5>(5 * ffk[l], 5 * ffk[m]) += w * pt.own;
        if (rank == 2)
          c->u.template block<5, 2>(5 * ffk[l], 2 * m) += w * pt.across.template leftCols<2>();
        else if (rank == 4)
          c->u.template block<5, 4>(5 * ffk[l], 4 * m) += w * pt.across;
      }
    }
  }
}

template <int P>
void TentKernel<P>::write_top(const std::vector<Geometry>& geo, const System& system, FrontSolution& front) const {
  // New front: the traces of the new tetrahedra on their top faces (face 0).
  const auto& ff0 = ref_.face_functions[0];
  for (std::size_t k = 0; k < geo.size(); ++k) {
    const Geometry& g = geo[k];
    const auto& c = system.solution(static_cast<int>(k));
    double* top = front.coefficients(g.triangle);
    for (int l = 0; l < nf; ++l)
      Eigen::Map<State>(top + 5 * ref_.top_to_mesh[g.r][l]) = c.template segment<5>(5 * ff0[l]);
  }
}

template <int P>
void TentKernel<P>::add_boundary_work(const std::vector<Geometry>& geo, const System& system,
                                      EdgeLedger& ledger) const {
  // Boundary work int s*.v* on boundary facets (outward n, so s* acts on the body).
  for (std::size_t k = 0; k < geo.size(); ++k) {
    const Geometry& g = geo[k];
    const auto& c = system.solution(static_cast<int>(k));
    for (const Facet& f : g.facets) {
      if (f.neighbour >= 0 || mesh_.edges[f.edge].triangles[1] >= 0) continue;
      const auto& rule = ref_.face_rules[f.face];
      const auto& ffk = ref_.face_functions[f.face];
      double work = 0;
      for (std::size_t q = 0; q < rule.points.size(); ++q) {
        State qk = State::Zero();
        for (int l = 0; l < nf; ++l) qk += rule.face_basis(l, q) * c.template segment<5>(5 * ffk[l]);
        const Vector6 y = boundary_targets(f, point_on(g, f, rule.points[q]), qk);
        work += rule.weights[q] * f.area * y.template segment<2>(0).dot(y.template segment<2>(2));
      }
      ledger.boundary_work[f.edge] += work;
    }
  }
}

template <int P>
void TentKernel<P>::report_sweeps(const Tent& tent, const std::vector<Geometry>& geo, const System& system) const {
  // Interface physics: report what this tent did on each overridden edge.
  for (std::size_t k = 0; k < geo.size(); ++k) {
    const Geometry& g = geo[k];
    for (const Facet& f : g.facets) {
      if (f.kind != FacetKind::model || !f.plus) continue;  // once per edge: from its side +
      model_->report(report_,
                     edge_sweep(tent, g, f, system.solution(static_cast<int>(k)), system.solution(f.neighbour)));
    }
  }
}

template <int P>
EdgeSweep TentKernel<P>::edge_sweep(const Tent& tent, const Geometry& g, const Facet& f, const Vector& plus_side,
                                    const Vector& minus_side) const {
  const int nface = f.face == 2 ? 1 : 2;
  EdgeSweep sweep;
  sweep.edge = f.edge;
  sweep.tent = &tent;
  const bool v_first = mesh_.edges[f.edge].vertices[0] == tent.vertex;
  const double t_far = g.p[f.face == 2 ? 1 : 2][2];
  sweep.lower_at_0 = v_first ? tent.t_bottom : t_far;
  sweep.upper_at_0 = v_first ? tent.t_top : t_far;
  sweep.lower_at_1 = v_first ? t_far : tent.t_bottom;
  sweep.upper_at_1 = v_first ? t_far : tent.t_top;
  Eigen::Matrix<double, 5 * nf, 1> cp, cm;  // the facet's Bernstein coefficients on sides + and -
  for (int l = 0; l < nf; ++l) {
    cp.template segment<5>(5 * l) = plus_side.template segment<5>(5 * ref_.face_functions[f.face][l]);
    cm.template segment<5>(5 * l) = minus_side.template segment<5>(5 * ref_.face_functions[nface][l]);
  }
  const FacetFrame frame = f.frame;
  const Eigen::Vector2d z = z_;
  const double tb = tent.t_bottom, tt = tent.t_top;
  sweep.traces = [cp, cm, frame, z, v_first, tb, tt, t_far](double s, double t, RiemannSide& plus, RiemannSide& minus) {
    const double sigma = v_first ? s : 1 - s;  // fraction from V to the far vertex
    const double l3 = (t - (1 - sigma) * tb - sigma * t_far) / (tt - tb);
    const Eigen::Vector3d mu(1 - sigma - l3, sigma, l3);  // over (V_old, far, V_new)
    const Eigen::VectorXd psi = triangle_bernstein(P, mu);
    State qp = State::Zero(), qm = State::Zero();
    for (int l = 0; l < nf; ++l) {
      qp += psi[l] * cp.template segment<5>(5 * l);
      qm += psi[l] * cm.template segment<5>(5 * l);
    }
    plus = {frame.R.transpose() * traction(qp, frame.n), frame.R.transpose() * velocity(qp), z};
    minus = {frame.R.transpose() * traction(qm, frame.n), frame.R.transpose() * velocity(qm), z};
  };
  return sweep;
}

}  // namespace

std::unique_ptr<TentSolver> make_tent_solver(int order, const TentSolverSetup& setup) {
  if (!setup.mesh || !setup.boundary) throw std::invalid_argument("make_tent_solver: mesh and boundary are required");
  switch (order) {
    case 1: return std::make_unique<TentKernel<1>>(setup);
    case 2: return std::make_unique<TentKernel<2>>(setup);
    case 3: return std::make_unique<TentKernel<3>>(setup);
    default:
      throw InputError("numerics", "numerics.order", std::to_string(order),
                       "the spacetime basis degree must be 1, 2 or 3");
  }
}

}  // namespace sdgfrac::sdg
