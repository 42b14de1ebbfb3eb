// Compatibility projection (see compatibility_projection.hpp).
#include "sdgfrac/sdg/compatibility_projection.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "sdgfrac/sdg/bernstein_basis.hpp"
#include "sdgfrac/sdg/edge_frame.hpp"
#include "sdgfrac/sdg/front.hpp"
#include "sdgfrac/sdg/riemann.hpp"
#include "sdgfrac/sdg/simplex_quadrature.hpp"

namespace sdgfrac::sdg {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

/// Column of stress component c (sxx, syy, sxy) of Bernstein function i on triangle t.
int stress_column(int t, int i, int c, int nb) { return (t * nb + i) * 3 + c; }

/// The compliance as the energy form: sigma : S sigma = s^T W s for s = (sxx, syy, sxy).
Eigen::Matrix3d energy_compliance(const ElasticMedium& medium) {
  Eigen::Matrix3d w;
  for (int j = 0; j < 3; ++j) w.col(j) = medium.compliance(Eigen::Vector3d::Unit(j));
  w.row(2) *= 2.0;  // sigma : eps counts sxy eps_xy twice
  return w;
}

/// Bernstein mass matrix of degree p on a triangle of the given area: int B_i B_j.
Eigen::MatrixXd bernstein_mass(int p, double area) {
  const SimplexQuadrature rule = triangle_quadrature(2 * p);
  const int n = triangle_basis_size(p);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t q = 0; q < rule.points.size(); ++q) {
    const Eigen::VectorXd b = triangle_bernstein(p, rule.points[q].head<3>());
    m += rule.weights[q] * area * b * b.transpose();
  }
  return m;
}

/// The weak divergence of triangle t: rows (psi_j, component r) of
/// int psi_j (div tau)_r for psi_j the Bernstein basis of degree p - 1, with
/// d B_beta / d lambda_k = p B^{p-1}_{beta - e_k}.
void divergence_rows(const mesh::Mesh& mesh, int t, int p, int first_row, Triplets& out) {
  const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
  const auto g = barycentric_gradients(mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
  const Eigen::MatrixXd m1 = bernstein_mass(p - 1, std::abs(triangle_area(mesh, t)));
  const auto beta = triangle_multi_indices(p);
  const int nb = triangle_basis_size(p), nb1 = triangle_basis_size(p - 1);
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < 3; ++k) {
      if (beta[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] == 0) continue;
      std::array<int, 3> lower = beta[static_cast<std::size_t>(i)];
      --lower[static_cast<std::size_t>(k)];
      const int l = triangle_index(p - 1, lower);
      for (int j = 0; j < nb1; ++j) {
        const double dx = p * g[static_cast<std::size_t>(k)].x() * m1(j, l);
        const double dy = p * g[static_cast<std::size_t>(k)].y() * m1(j, l);
        const int rx = first_row + 2 * j, ry = rx + 1;
        out.emplace_back(rx, stress_column(t, i, 0, nb), dx);  // d sxx / dx
        out.emplace_back(rx, stress_column(t, i, 2, nb), dy);  // d sxy / dy
        out.emplace_back(ry, stress_column(t, i, 2, nb), dx);  // d sxy / dx
        out.emplace_back(ry, stress_column(t, i, 1, nb), dy);  // d syy / dy
      }
    }
}

/// Barycentric point of triangle t at parameter s of the edge (a -> b).
Eigen::Vector3d edge_point_in(const mesh::Mesh& mesh, int t, int a, int b, double s) {
  const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (tri[static_cast<std::size_t>(k)] == a) l[k] = 1 - s;
    if (tri[static_cast<std::size_t>(k)] == b) l[k] = s;
  }
  return l;
}

double binomial(int n, int k) {
  double r = 1;
  for (int j = 1; j <= k; ++j) r = r * (n - k + j) / j;
  return r;
}

/// The Gauss points of an edge for the degree-p rows: f(s, x, w |e|) at
/// parameter s (a -> b) and point x.
template <class F>
void for_edge_points(const mesh::Mesh& mesh, int edge, int p, F&& f) {
  const auto& e = mesh.edges[static_cast<std::size_t>(edge)];
  const mesh::Point xa = mesh.vertices[e.vertices[0]], xb = mesh.vertices[e.vertices[1]];
  const double length = (xb - xa).norm();
  std::vector<double> s, w;
  gauss_legendre_unit(p + 3, s, w);  // exact for the P_p x P_p products of straight edges, and more
  for (std::size_t q = 0; q < s.size(); ++q) f(s[q], mesh::Point((1 - s[q]) * xa + s[q] * xb), w[q] * length);
}

/// Bernstein polynomial k of degree p along an edge, at parameter s.
double edge_bernstein(int p, int k, double s) { return binomial(p, k) * std::pow(1 - s, p - k) * std::pow(s, k); }

/// How a boundary row takes the traction: on the facet's own normal, or, for
/// a facet standing in for a curved boundary, on the true normal c(x) with
/// the weight M(n, c) of the scheme's curved-boundary target
/// (riemann.hpp's curved_boundary_weight).
struct RowNormal {
  std::function<Eigen::Vector2d(const mesh::Point&)> true_normal;  ///< empty: the facet's n
  Eigen::Vector2d n;
  Eigen::Vector2d c(const mesh::Point& x) const { return true_normal ? true_normal(x) : n; }
  Eigen::Matrix2d weight(const mesh::Point& x) const {
    return true_normal ? curved_boundary_weight(n, true_normal(x)) : Eigen::Matrix2d::Identity();
  }
};

/// Rows (phi_k, component r) of sign * int_e phi_k (M tau_t c)_r ds for the
/// Bernstein polynomials phi_k of degree p along the edge, c(x) the normal
/// the traction is taken on and M its weight (RowNormal).
void traction_rows(const mesh::Mesh& mesh, int edge, int t, double sign, int p, int first_row, const RowNormal& normal,
                   Triplets& out) {
  const auto& e = mesh.edges[static_cast<std::size_t>(edge)];
  const int nb = triangle_basis_size(p);
  for_edge_points(mesh, edge, p, [&](double s, const mesh::Point& x, double wl) {
    const Eigen::Vector2d c = normal.c(x);
    const Eigen::Matrix2d m = normal.weight(x);
    // M (unit stress of component k) c, for sxx, syy, sxy.
    const std::array<Eigen::Vector2d, 3> traction{m * Eigen::Vector2d(c.x(), 0), m * Eigen::Vector2d(0, c.y()),
                                                  m * Eigen::Vector2d(c.y(), c.x())};
    const Eigen::VectorXd b = triangle_bernstein(p, edge_point_in(mesh, t, e.vertices[0], e.vertices[1], s));
    for (int k = 0; k <= p; ++k) {
      const double f = sign * wl * edge_bernstein(p, k, s);
      const int rx = first_row + 2 * k, ry = rx + 1;
      for (int i = 0; i < nb; ++i)
        for (int comp = 0; comp < 3; ++comp) {
          const Eigen::Vector2d v = f * b[i] * traction[static_cast<std::size_t>(comp)];
          if (v.x() != 0) out.emplace_back(rx, stress_column(t, i, comp, nb), v.x());
          if (v.y() != 0) out.emplace_back(ry, stress_column(t, i, comp, nb), v.y());
        }
    }
  });
}

/// The values int_e phi_k load(x)_r ds of the rows from first_row.
void load_values(const mesh::Mesh& mesh, int edge, int p, int first_row,
                 const std::function<Eigen::Vector2d(const mesh::Point&)>& load, Eigen::VectorXd& f) {
  for_edge_points(mesh, edge, p, [&](double s, const mesh::Point& x, double wl) {
    const Eigen::Vector2d l = load(x);
    for (int k = 0; k <= p; ++k) {
      const double phi = wl * edge_bernstein(p, k, s);
      f[first_row + 2 * k] += phi * l.x();
      f[first_row + 2 * k + 1] += phi * l.y();
    }
  });
}

}  // namespace

struct CompatibilityProjection::Impl {
  const mesh::Mesh* mesh = nullptr;
  int order = 1, nb = 3;
  std::vector<int> edge_row;                             ///< first constraint row of each edge
  Eigen::SparseMatrix<double> B;                         ///< constraints x stress dofs
  Eigen::SparseMatrix<double> G_inv;                     ///< block-diagonal inverse compliance mass
  std::vector<Eigen::MatrixXd> G;                        ///< compliance mass of each triangle (3 nb x 3 nb)
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> K;  ///< B G^-1 B^T (shifted)
  Eigen::SparseMatrix<double> K_exact;                   ///< unshifted, for refinement

  Eigen::VectorXd lagrange(const Eigen::VectorXd& r) const {
    Eigen::VectorXd lambda = K.solve(r);
    for (int pass = 0; pass < 2; ++pass) lambda += K.solve(r - K_exact * lambda);
    return lambda;
  }

  Eigen::VectorXd gather(const FrontSolution& front) const {
    Eigen::VectorXd s(B.cols());
    for (std::size_t t = 0; t < front.triangle_count(); ++t) {
      const double* c = front.coefficients(static_cast<int>(t));
      for (int i = 0; i < nb; ++i)
        for (int k = 0; k < 3; ++k) s[stress_column(static_cast<int>(t), i, k, nb)] = c[5 * i + k];
    }
    return s;
  }
};

CompatibilityProjection::CompatibilityProjection(const mesh::Mesh& mesh, const ElasticMedium& medium, int order,
                                                 const BoundaryConditions& boundary, std::vector<char> free_faces)
    : free_faces_(std::move(free_faces)), impl_(std::make_unique<Impl>()) {
  if (order < 1) throw std::invalid_argument("CompatibilityProjection: order < 1");
  if (free_faces_.size() != mesh.edge_count())
    throw std::invalid_argument("CompatibilityProjection: one free-face flag per edge");
  Impl& m = *impl_;
  m.mesh = &mesh;
  m.edge_row.resize(mesh.edge_count());
  m.order = order;
  m.nb = triangle_basis_size(order);
  const int nb = m.nb, nb1 = triangle_basis_size(order - 1), ne = order + 1;
  const int triangles = static_cast<int>(mesh.triangle_count());
  Triplets b;
  int row = 0;
  for (int t = 0; t < triangles; ++t, row += 2 * nb1) divergence_rows(mesh, t, order, row, b);
  for (std::size_t k = 0; k < mesh.edge_count(); ++k) {
    const int edge = static_cast<int>(k);
    const auto& e = mesh.edges[k];
    const EdgeFrame frame = edge_frame(mesh, edge);
    const RowNormal chord{{}, frame.n};
    m.edge_row[k] = row;
    if (e.triangles[1] < 0) {  // boundary: tau n = 0 (M tau c = 0 on the true normal of a curved boundary)
      traction_rows(mesh, edge, e.triangles[0], 1.0, order, row, RowNormal{boundary.on(e.tag).true_normal, frame.n}, b);
      row += 2 * ne;
    } else if (free_faces_[k]) {  // each face on its own: tau+ n = 0, tau- n = 0
      traction_rows(mesh, edge, e.triangles[0], 1.0, order, row, chord, b);
      row += 2 * ne;
      traction_rows(mesh, edge, e.triangles[1], 1.0, order, row, chord, b);
      row += 2 * ne;
    } else {  // bonded: (tau+ - tau-) n = 0
      traction_rows(mesh, edge, e.triangles[0], 1.0, order, row, chord, b);
      traction_rows(mesh, edge, e.triangles[1], -1.0, order, row, chord, b);
      row += 2 * ne;
    }
  }
  const int dofs = 3 * nb * triangles;
  m.B.resize(row, dofs);
  m.B.setFromTriplets(b.begin(), b.end());

  // G = M (x) W per triangle, W the energy compliance; G^-1 = M^-1 (x) W^-1.
  const Eigen::Matrix3d w = energy_compliance(medium);
  const Eigen::Matrix3d w_inv = w.inverse();
  Triplets gi;
  m.G.resize(static_cast<std::size_t>(triangles));
  for (int t = 0; t < triangles; ++t) {
    const Eigen::MatrixXd mass = bernstein_mass(order, std::abs(triangle_area(mesh, t)));
    const Eigen::MatrixXd mass_inv = mass.llt().solve(Eigen::MatrixXd::Identity(nb, nb));
    Eigen::MatrixXd g(3 * nb, 3 * nb);
    for (int i = 0; i < nb; ++i)
      for (int j = 0; j < nb; ++j) {
        g.block<3, 3>(3 * i, 3 * j) = mass(i, j) * w;
        const Eigen::Matrix3d block = mass_inv(i, j) * w_inv;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            gi.emplace_back(stress_column(t, i, r, nb), stress_column(t, j, c, nb), block(r, c));
      }
    m.G[static_cast<std::size_t>(t)] = g;
  }
  m.G_inv.resize(dofs, dofs);
  m.G_inv.setFromTriplets(gi.begin(), gi.end());

  // K = B G^-1 B^T is singular along the rigid motions (lambda = a rigid
  // displacement leaves every constraint functional unchanged); B sigma is
  // orthogonal to them, so a tiny shift plus refinement against the unshifted
  // K gives the minimum-norm solution's B^T lambda.
  m.K_exact = m.B * m.G_inv * m.B.transpose();
  double diag = 0;
  for (int k = 0; k < m.K_exact.rows(); ++k) diag = std::max(diag, m.K_exact.coeff(k, k));
  m.K.setShift(1e-12 * diag);
  m.K.compute(m.K_exact);
  if (m.K.info() != Eigen::Success) throw std::runtime_error("CompatibilityProjection: factorisation failed");
}

CompatibilityProjection::~CompatibilityProjection() = default;

std::size_t CompatibilityProjection::constraint_count() const { return static_cast<std::size_t>(impl_->B.rows()); }

Eigen::VectorXd CompatibilityProjection::constraints(const FrontSolution& front) const {
  return impl_->B * impl_->gather(front);
}

double CompatibilityProjection::apply(FrontSolution& front) const {
  const Impl& m = *impl_;
  if (front.order() != m.order || static_cast<int>(front.triangle_count()) * 3 * m.nb != m.B.cols())
    throw std::invalid_argument("CompatibilityProjection::apply: front of another mesh or order");
  const Eigen::VectorXd sigma = m.gather(front);
  const Eigen::VectorXd lambda = m.lagrange(m.B * sigma);
  const Eigen::VectorXd projected = m.G_inv * (m.B.transpose() * lambda);
  double removed = 0;
  const int block = 3 * m.nb;
  for (std::size_t t = 0; t < front.triangle_count(); ++t) {
    const Eigen::VectorXd tau = sigma.segment(static_cast<Eigen::Index>(t) * block, block) -
                                projected.segment(static_cast<Eigen::Index>(t) * block, block);
    removed += 0.5 * tau.dot(m.G[t] * tau);
    double* c = front.coefficients(static_cast<int>(t));
    for (int i = 0; i < m.nb; ++i)
      for (int k = 0; k < 3; ++k) c[5 * i + k] = projected[stress_column(static_cast<int>(t), i, k, m.nb)];
  }
  return removed;
}

Eigen::VectorXd CompatibilityProjection::stationary_forces(const BoundaryConditions& boundary, double t) const {
  const Impl& m = *impl_;
  const mesh::Mesh& mesh = *m.mesh;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.B.rows());
  for (std::size_t k = 0; k < mesh.edge_count(); ++k) {
    const int edge = static_cast<int>(k), row = m.edge_row[k];
    const auto& e = mesh.edges[k];
    const Eigen::Vector2d n = edge_frame(mesh, edge).n;
    if (e.triangles[1] < 0) {
      const BoundaryCondition& bc = boundary.on(e.tag);
      const RowNormal normal{bc.true_normal, n};
      if (bc.kind == BoundaryKind::traction && bc.traction)
        load_values(
            mesh, edge, m.order, row,
            [&](const mesh::Point& x) -> Eigen::Vector2d { return normal.weight(x) * bc.traction(x, t, normal.c(x)); },
            f);
      if (bc.kind == BoundaryKind::absorbing && bc.exterior)
        load_values(
            mesh, edge, m.order, row,
            [&](const mesh::Point& x) -> Eigen::Vector2d {
              const State q = bc.exterior(x, t);
              const Eigen::Vector2d c = normal.c(x);
              return normal.weight(x) * Eigen::Vector2d(q[0] * c.x() + q[2] * c.y(), q[2] * c.x() + q[1] * c.y());
            },
            f);
    } else if (free_faces_[k] && e.tag == mesh::EdgeTag::perforation &&
               boundary.perforation == PerforationFaces::pressurised && boundary.perforation_pressure) {
      const double p = boundary.perforation_pressure(t);
      const auto load = [&](const mesh::Point&) -> Eigen::Vector2d { return -p * n; };
      load_values(mesh, edge, m.order, row, load, f);                      // face + : sigma+ n = -p n
      load_values(mesh, edge, m.order, row + 2 * (m.order + 1), load, f);  // face - : sigma- (-n) = -p (-n)
    }
  }
  return f;
}

void CompatibilityProjection::nearest_stationary(const Eigen::VectorXd& forces, FrontSolution& front) const {
  const Impl& m = *impl_;
  if (front.order() != m.order || static_cast<int>(front.triangle_count()) * 3 * m.nb != m.B.cols())
    throw std::invalid_argument("CompatibilityProjection::nearest_stationary: front of another mesh or order");
  if (forces.size() != m.B.rows())
    throw std::invalid_argument("CompatibilityProjection::nearest_stationary: forces size");
  const Eigen::VectorXd anchor = m.gather(front);
  const Eigen::VectorXd sigma = anchor + m.G_inv * (m.B.transpose() * m.lagrange(forces - m.B * anchor));
  for (std::size_t t = 0; t < front.triangle_count(); ++t) {
    double* c = front.coefficients(static_cast<int>(t));
    for (int i = 0; i < m.nb; ++i) {
      for (int k = 0; k < 3; ++k) c[5 * i + k] = sigma[stress_column(static_cast<int>(t), i, k, m.nb)];
      c[5 * i + 3] = c[5 * i + 4] = 0;
    }
  }
}

std::vector<char> free_face_flags(const mesh::Mesh& mesh, const BoundaryConditions& boundary,
                                  const std::function<bool(int)>& overridden) {
  std::vector<char> flags(mesh.edge_count(), 0);
  for (std::size_t k = 0; k < mesh.edge_count(); ++k) {
    const auto& e = mesh.edges[k];
    if (e.triangles[1] < 0) continue;
    const bool model = overridden && overridden(static_cast<int>(k));
    const bool pressurised =
        e.tag == mesh::EdgeTag::perforation && boundary.perforation == PerforationFaces::pressurised;
    flags[k] = model || pressurised;
  }
  return flags;
}

}  // namespace sdgfrac::sdg
