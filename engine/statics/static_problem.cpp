// Assembly, pinning, sparse Cholesky solve and rigid-motion gauge of the
// static elasticity problem (static_elasticity.hpp).
#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <cmath>
#include <stdexcept>

#include "sdgfrac/statics/static_elasticity.hpp"

namespace sdgfrac::statics {
namespace {

// Three-point rule of degree 2 on a triangle (barycentric points, weights sum to 1).
constexpr double q_a = 2.0 / 3.0, q_b = 1.0 / 6.0;
const std::array<Eigen::Vector3d, 3> stiffness_points = {Eigen::Vector3d(q_a, q_b, q_b), Eigen::Vector3d(q_b, q_a, q_b),
                                                         Eigen::Vector3d(q_b, q_b, q_a)};

// Six-point rule of degree 4 (Strang & Fix) for the momentum gauge.
std::array<std::pair<Eigen::Vector3d, double>, 6> degree4_rule() {
  const double a = 0.445948490915965, wa = 0.223381589678011;
  const double b = 0.091576213509771, wb = 0.109951743655322;
  return {{{Eigen::Vector3d(a, a, 1 - 2 * a), wa},
           {Eigen::Vector3d(a, 1 - 2 * a, a), wa},
           {Eigen::Vector3d(1 - 2 * a, a, a), wa},
           {Eigen::Vector3d(b, b, 1 - 2 * b), wb},
           {Eigen::Vector3d(b, 1 - 2 * b, b), wb},
           {Eigen::Vector3d(1 - 2 * b, b, b), wb}}};
}

// Three-point Gauss-Legendre on [0, 1] (degree 5).
const std::array<double, 3> gauss_s = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
const std::array<double, 3> gauss_w = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

// The three rigid motions at x: translations along x and y, rotation about the origin.
Eigen::Matrix<double, 2, 3> rigid_motions(const mesh::Point& x) {
  Eigen::Matrix<double, 2, 3> r;
  r << 1, 0, -x.y(), 0, 1, x.x();
  return r;
}

Eigen::MatrixXd nodal_rigid_motions(const LagrangeSpace& space) {
  Eigen::MatrixXd R(2 * space.node_count(), 3);
  for (int n = 0; n < space.node_count(); ++n) R.middleRows<2>(2 * n) = rigid_motions(space.node_position(n));
  return R;
}

// Face of triangle t opposite local vertex i: its nodes, end points and outward unit normal.
struct Face {
  std::array<int, 3> nodes{-1, -1, -1};
  mesh::Point a, b;
  Eigen::Vector2d normal;
};

Face face_of(const LagrangeSpace& space, int t, int i) {
  const mesh::Mesh& m = space.mesh();
  const auto local = space.side_local_nodes(i);
  Face f;
  for (int k = 0; k < space.order() + 1; ++k) f.nodes[k] = space.node(t, local[k]);
  f.a = m.vertices[m.triangles[t][local[0]]];
  f.b = m.vertices[m.triangles[t][local[1]]];
  // Counter-clockwise triangle: the side j -> k has the body on its left, outward is right.
  const Eigen::Vector2d d = f.b - f.a;
  f.normal = Eigen::Vector2d(d.y(), -d.x()).normalized();
  return f;
}

const TractionField* traction_for(const LagrangeSpace& space, const StaticLoad& load, int e) {
  const mesh::Edge& edge = space.mesh().edges[e];
  if (edge.triangles[1] < 0) {
    if (edge.tag == mesh::EdgeTag::wellbore_wall) return &load.wall;
    if (edge.tag == mesh::EdgeTag::perforation) return &load.perforation;
    return &load.outer;
  }
  if (!space.is_slit(e)) return nullptr;
  return edge.tag == mesh::EdgeTag::perforation ? &load.perforation : &load.crack;
}

// Local index of edge e in triangle t.
int side_index(const mesh::Mesh& m, int t, int e) {
  for (int i = 0; i < 3; ++i)
    if (m.triangle_edges[t][i] == e) return i;
  throw std::logic_error("statics: edge not in its triangle");
}

}  // namespace

struct StaticProblem::Factorisation {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
};

Eigen::Matrix3d plane_strain_elasticity(const sdg::Material& material) {
  const double lambda = material.lambda(), mu = material.mu();
  Eigen::Matrix3d D;
  D << lambda + 2 * mu, lambda, 0, lambda, lambda + 2 * mu, 0, 0, 0, mu;
  return D;
}

Eigen::MatrixXd element_stiffness(const LagrangeSpace& space, int t, const Eigen::Matrix3d& D) {
  const int n = space.local_nodes();
  const double area = mesh::triangle_area(space.mesh(), t);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  Eigen::MatrixXd B(3, 2 * n);
  for (const Eigen::Vector3d& L : stiffness_points) {
    const auto dN = space.shape_gradients(t, L);
    B.setZero();
    for (int a = 0; a < n; ++a) {
      B(0, 2 * a) = dN(a, 0);
      B(1, 2 * a + 1) = dN(a, 1);
      B(2, 2 * a) = dN(a, 1);
      B(2, 2 * a + 1) = dN(a, 0);
    }
    K.noalias() += (area / 3.0) * B.transpose() * D * B;
  }
  return K;
}

Eigen::VectorXd load_vector(const LagrangeSpace& space, const StaticLoad& load) {
  const mesh::Mesh& m = space.mesh();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * space.node_count());
  for (int e = 0; e < static_cast<int>(m.edge_count()); ++e) {
    const TractionField* traction = traction_for(space, load, e);
    if (traction == nullptr || !*traction) continue;
    for (int side = 0; side < 2; ++side) {
      const int t = m.edges[e].triangles[side];
      if (t < 0) continue;
      const Face face = face_of(space, t, side_index(m, t, e));
      const double length = (face.b - face.a).norm();
      for (int g = 0; g < 3; ++g) {
        const mesh::Point x = face.a + gauss_s[g] * (face.b - face.a);
        const Eigen::Vector2d tr = (*traction)(x, face.normal);
        const Eigen::Vector3d N = space.edge_shape(gauss_s[g]);
        for (int k = 0; k < space.order() + 1; ++k) f.segment<2>(2 * face.nodes[k]) += gauss_w[g] * length * N[k] * tr;
      }
    }
  }
  return f;
}

StaticProblem::StaticProblem(const mesh::Mesh& m, const sdg::Material& material, int order, std::vector<bool> slit)
    : space_(std::make_shared<LagrangeSpace>(m, order, std::move(slit))),
      locator_(std::make_shared<TriangleLocator>(m)),
      material_(material),
      factorisation_(std::make_unique<Factorisation>()) {
  const LagrangeSpace& space = *space_;
  const int dofs = dof_count();
  // Minimal pin set: vertices A (leftmost) and B (rightmost); A both
  // components, B the component across AB.
  int a = 0, b = 0;
  for (int v = 0; v < static_cast<int>(m.vertex_count()); ++v) {
    if (m.vertices[v].x() < m.vertices[a].x()) a = v;
    if (m.vertices[v].x() > m.vertices[b].x()) b = v;
  }
  const int node_a = space.vertex_nodes(a).front(), node_b = space.vertex_nodes(b).front();
  const mesh::Point ab = m.vertices[b] - m.vertices[a];
  if (a == b || ab.norm() == 0) throw std::invalid_argument("statics: mesh too small to pin");
  free_index_.assign(dofs, 0);
  free_index_[2 * node_a] = free_index_[2 * node_a + 1] = -1;
  free_index_[2 * node_b + (std::abs(ab.x()) >= std::abs(ab.y()) ? 1 : 0)] = -1;
  int rows = 0;
  for (int& k : free_index_)
    if (k == 0) k = rows++;

  const Eigen::Matrix3d D = plane_strain_elasticity(material);
  const int n = space.local_nodes();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(m.triangle_count() * 4 * n * n);
  for (int t = 0; t < static_cast<int>(m.triangle_count()); ++t) {
    const Eigen::MatrixXd K = element_stiffness(space, t, D);
    for (int i = 0; i < 2 * n; ++i) {
      const int I = free_index_[2 * space.node(t, i / 2) + i % 2];
      if (I < 0) continue;
      for (int j = 0; j < 2 * n; ++j) {
        const int J = free_index_[2 * space.node(t, j / 2) + j % 2];
        if (J >= 0) entries.emplace_back(I, J, K(i, j));
      }
    }
  }
  Eigen::SparseMatrix<double> K(rows, rows);
  K.setFromTriplets(entries.begin(), entries.end());
  factorisation_->ldlt.compute(K);
  if (factorisation_->ldlt.info() != Eigen::Success)
    throw std::runtime_error("statics: the stiffness matrix could not be factorised (disconnected mesh piece?)");
}

StaticProblem::~StaticProblem() = default;

StaticField StaticProblem::solve(const StaticLoad& load, RigidBodyGauge gauge) const {
  const LagrangeSpace& space = *space_;
  const mesh::Mesh& m = space.mesh();
  Eigen::VectorXd f = load_vector(space, load);
  // Self-equilibrate: f <- f - R (R^T R)^-1 R^T f.
  const Eigen::MatrixXd R = nodal_rigid_motions(space);
  const Eigen::Vector3d resultant = R.transpose() * f;
  double scale = 0, size = 0;
  for (const auto& x : m.vertices) size = std::max(size, x.norm());
  for (int k = 0; k < f.size(); ++k) scale += std::abs(f[k]);
  const double imbalance =
      scale > 0 ? Eigen::Vector3d(resultant[0], resultant[1], resultant[2] / std::max(size, 1e-300)).norm() / scale
                : 0.0;
  f -= R * (R.transpose() * R).ldlt().solve(resultant);

  Eigen::VectorXd reduced(factorisation_->ldlt.rows());
  for (int k = 0; k < f.size(); ++k)
    if (free_index_[k] >= 0) reduced[free_index_[k]] = f[k];
  const Eigen::VectorXd solved = factorisation_->ldlt.solve(reduced);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(f.size());
  for (int k = 0; k < f.size(); ++k)
    if (free_index_[k] >= 0) u[k] = solved[free_index_[k]];

  // Gauge: remove the rigid motion c with G c = b (see the header).
  StaticField pinned(space_, locator_, material_, u, imbalance);
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  if (gauge == RigidBodyGauge::outer_impedance) {
    for (int e = 0; e < static_cast<int>(m.edge_count()); ++e) {
      const mesh::Edge& edge = m.edges[e];
      if (edge.tag != mesh::EdgeTag::outer_boundary || edge.triangles[1] >= 0) continue;
      const int t = edge.triangles[0];
      const Face face = face_of(space, t, side_index(m, t, e));
      const Eigen::Matrix2d W = sdg::dashpot_matrix(material_, face.normal);
      const double length = (face.b - face.a).norm();
      for (int g = 0; g < 3; ++g) {
        const mesh::Point x = face.a + gauss_s[g] * (face.b - face.a);
        Eigen::Vector2d ux = Eigen::Vector2d::Zero();
        const Eigen::Vector3d N = space.edge_shape(gauss_s[g]);
        for (int k = 0; k < space.order() + 1; ++k) ux += N[k] * u.segment<2>(2 * face.nodes[k]);
        const Eigen::Matrix<double, 2, 3> r = rigid_motions(x);
        G += gauss_w[g] * length * r.transpose() * W * r;
        rhs += gauss_w[g] * length * r.transpose() * W * ux;
      }
    }
  } else {
    for (int t = 0; t < static_cast<int>(m.triangle_count()); ++t) {
      const double area = mesh::triangle_area(m, t);
      const auto& tri = m.triangles[t];
      for (const auto& [L, w] : degree4_rule()) {
        const mesh::Point x = L[0] * m.vertices[tri[0]] + L[1] * m.vertices[tri[1]] + L[2] * m.vertices[tri[2]];
        const Eigen::Matrix<double, 2, 3> r = rigid_motions(x);
        G += w * area * material_.density * r.transpose() * r;
        rhs += w * area * material_.density * r.transpose() * pinned.displacement(t, L);
      }
    }
  }
  u -= R * G.ldlt().solve(rhs);
  return StaticField(space_, locator_, material_, std::move(u), imbalance);
}

}  // namespace sdgfrac::statics
