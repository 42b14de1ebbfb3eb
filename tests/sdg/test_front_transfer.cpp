// Moving the front onto another mesh of the domain (front_transfer.hpp):
// exact for fields of P_p, an exact copy on triangles both meshes share,
// conserving the integral of every component and never raising the L2 norm.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/bernstein_basis.hpp"
#include "sdgfrac/sdg/front_solution.hpp"
#include "sdgfrac/sdg/front_transfer.hpp"

namespace sdgfrac::sdg {
namespace {

using mesh::Mesh;
using mesh::Point;

constexpr double width = 2.0, height = 1.0;

Mesh rectangle(int nx, int ny) { return mesh::structured_rectangle(0.0, 0.0, width, height, nx, ny); }

bool on_boundary(const Point& x) { return x.x() == 0.0 || x.x() == width || x.y() == 0.0 || x.y() == height; }

/// The mesh with every interior vertex for which `moves` holds shifted by up
/// to `fraction` of a cell side in x and y (seeded); build_topology throws if
/// a triangle turned clockwise.
Mesh perturbed(
    Mesh m, int nx, int ny, double fraction, unsigned seed,
    const std::function<bool(const Point&)>& moves = [](const Point&) { return true; }) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> shift(-fraction, fraction);
  for (Point& x : m.vertices) {
    const double dx = shift(rng) * width / nx, dy = shift(rng) * height / ny;
    if (!on_boundary(x) && moves(x)) x += Point(dx, dy);
  }
  build_topology(m, {});
  return m;
}

/// The mesh with the vertex list of triangle t rotated by t % 3 places.
Mesh rotated(Mesh m) {
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    std::rotate(m.triangles[t].begin(), m.triangles[t].begin() + static_cast<std::ptrdiff_t>(t % 3),
                m.triangles[t].end());
  build_topology(m, {});
  return m;
}

Point at(const Mesh& m, int t, const Eigen::Vector3d& l) {
  const auto& tri = m.triangles[static_cast<std::size_t>(t)];
  return l[0] * m.vertices[tri[0]] + l[1] * m.vertices[tri[1]] + l[2] * m.vertices[tri[2]];
}

/// Barycentric points where fields are compared: the vertices, the centroid
/// and two points without symmetry.
const std::vector<Eigen::Vector3d>& sample_points() {
  static const std::vector<Eigen::Vector3d> points = {
      {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.3, 0.1}, {0.15, 0.2, 0.65}};
  return points;
}

/// A field whose components are polynomials of total degree `degree` in
/// (x, y), all monomials present with different coefficients.
std::function<State(const Point&)> polynomial_field(int degree) {
  return [degree](const Point& x) {
    State q = State::Zero();
    for (int a = 0; a < 5; ++a)
      for (int i = 0; i <= degree; ++i)
        for (int j = 0; i + j <= degree; ++j)
          q[a] += std::sin(1.0 + a + 3.0 * i + 7.0 * j) * std::pow(x.x(), i) * std::pow(x.y(), j);
    return q;
  };
}

/// A front with uniform random coefficients in [-1, 1]: discontinuous from
/// triangle to triangle, in no target space.
FrontSolution random_front(int order, const Mesh& m, unsigned seed) {
  FrontSolution front(order, m.triangle_count());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    double* c = front.coefficients(static_cast<int>(t));
    for (int k = 0; k < 5 * front.face_size(); ++k) c[k] = value(rng);
  }
  return front;
}

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

/// int_T B_beta dx = |T| / (number of Bernstein functions): the integral of
/// every component, from the coefficients.
State integral(const Mesh& m, const FrontSolution& front) {
  State sum = State::Zero();
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const double* c = front.coefficients(static_cast<int>(t));
    for (int j = 0; j < front.face_size(); ++j)
      sum += mesh::triangle_area(m, static_cast<int>(t)) / front.face_size() * Eigen::Map<const State>(c + 5 * j);
  }
  return sum;
}

/// ||u||^2 summed over the 5 components, with the exact Bernstein Gram
/// matrix int_T B_a B_b dx = |T| 2 (p!)^2 (a + b)! / (a! b! (2p + 2)!).
double norm_squared(const Mesh& m, const FrontSolution& front) {
  const int p = front.order();
  const auto idx = triangle_multi_indices(p);
  const int n = front.face_size();
  Eigen::MatrixXd gram(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      double g = 2.0 * factorial(p) * factorial(p) / factorial(2 * p + 2);
      for (int k = 0; k < 3; ++k) g *= factorial(idx[a][k] + idx[b][k]) / (factorial(idx[a][k]) * factorial(idx[b][k]));
      gram(a, b) = g;
    }
  double sum = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const Eigen::Map<const Eigen::MatrixXd> c(front.coefficients(static_cast<int>(t)), 5, n);
    sum += mesh::triangle_area(m, static_cast<int>(t)) * (c * gram * c.transpose()).trace();
  }
  return sum;
}

/// Largest |component| of `field` at the sample points of `m`.
double field_scale(const Mesh& m, const std::function<State(const Point&)>& field) {
  double scale = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (const auto& l : sample_points())
      scale = std::max(scale, field(at(m, static_cast<int>(t), l)).cwiseAbs().maxCoeff());
  return scale;
}

/// The largest difference between `front` on `m` and `field` at the sample points.
double max_error(const Mesh& m, const FrontSolution& front, const std::function<State(const Point&)>& field) {
  double error = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (const auto& l : sample_points()) {
      const int ti = static_cast<int>(t);
      error = std::max(error, (front.evaluate(ti, l) - field(at(m, ti, l))).cwiseAbs().maxCoeff());
    }
  return error;
}

/// Two meshes of [0, 2] x [0, 1] of which neither nests in the other: a
/// structured 8 x 4 and a perturbed 11 x 7 with rotated vertex orders.
struct NonNestedPair {
  Mesh coarse = rectangle(8, 4);
  Mesh fine = rotated(perturbed(rectangle(11, 7), 11, 7, 0.2, 17));
};

std::vector<int> no_match(const Mesh& to) { return std::vector<int>(to.triangle_count(), -1); }

TEST(FrontTransfer, FieldOfTheTargetSpaceTransfersExactlyBetweenNonNestedMeshes) {
  const NonNestedPair meshes;
  const auto match = matching_triangles(meshes.coarse, meshes.fine);
  ASSERT_EQ(std::count(match.begin(), match.end(), -1), static_cast<std::ptrdiff_t>(match.size()));
  for (int p = 1; p <= 3; ++p) {
    const auto field = polynomial_field(p);
    for (const bool coarse_to_fine : {true, false}) {
      const Mesh& from = coarse_to_fine ? meshes.coarse : meshes.fine;
      const Mesh& to = coarse_to_fine ? meshes.fine : meshes.coarse;
      FrontSolution source(p, from.triangle_count());
      source.project(from, field);
      const FrontSolution moved = transfer_front(from, source, to, matching_triangles(from, to));
      EXPECT_EQ(moved.order(), p);
      ASSERT_EQ(moved.triangle_count(), to.triangle_count());
      EXPECT_LT(max_error(to, moved, field), 1e-12 * field_scale(to, field))
          << "p = " << p << (coarse_to_fine ? ", coarse to fine" : ", fine to coarse");
    }
  }
}

TEST(FrontTransfer, SameMeshWithRotatedVertexOrderCopiesTheCoefficients) {
  const Mesh from = perturbed(rectangle(8, 4), 8, 4, 0.2, 5);
  const Mesh to = rotated(from);
  std::vector<int> identity(from.triangle_count());
  std::iota(identity.begin(), identity.end(), 0);
  ASSERT_EQ(matching_triangles(from, to), identity);
  for (int p = 1; p <= 3; ++p) {
    // A field of P_p: the moved front equals it wherever it is evaluated.
    const auto field = polynomial_field(p);
    FrontSolution projected(p, from.triangle_count());
    projected.project(from, field);
    const FrontSolution moved_field = transfer_front(from, projected, to, identity);
    EXPECT_LT(max_error(to, moved_field, field), 1e-13 * field_scale(to, field)) << "p = " << p;

    // A random front: every triangle keeps its own coefficient values bit for
    // bit (only their order changes) and the same polynomial.
    const FrontSolution source = random_front(p, from, 11 + p);
    const FrontSolution moved = transfer_front(from, source, to, identity);
    for (std::size_t t = 0; t < to.triangle_count(); ++t) {
      const int ti = static_cast<int>(t);
      const int n = 5 * source.face_size();
      std::vector<double> a(source.coefficients(ti), source.coefficients(ti) + n);
      std::vector<double> b(moved.coefficients(ti), moved.coefficients(ti) + n);
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      EXPECT_EQ(a, b) << "p = " << p << ", triangle " << t;
      for (const auto& l : sample_points()) {
        // The same physical point in the source triangle's barycentrics: vertex k
        // of the target is vertex (k + t % 3) % 3 of the source.
        Eigen::Vector3d ls;
        for (int k = 0; k < 3; ++k) ls[(k + static_cast<int>(t % 3)) % 3] = l[k];
        EXPECT_LT((moved.evaluate(ti, l) - source.evaluate(ti, ls)).cwiseAbs().maxCoeff(), 1e-15 * 8)
            << "p = " << p << ", triangle " << t;
      }
    }
  }
}

TEST(FrontTransfer, IntegralOfEveryComponentIsConserved) {
  const NonNestedPair meshes;
  // A mesh sharing the triangles of its left half with the coarse mesh: both paths at once.
  const Mesh half_moved = perturbed(meshes.coarse, 8, 4, 0.2, 23, [](const Point& x) { return x.x() > 1.0; });
  const auto half_match = matching_triangles(meshes.coarse, half_moved);
  const auto unmatched = std::count(half_match.begin(), half_match.end(), -1);
  ASSERT_GT(unmatched, 0);
  ASSERT_LT(unmatched, static_cast<std::ptrdiff_t>(half_match.size()));
  for (int p = 1; p <= 3; ++p)
    for (const auto& [from, to] : {std::pair{&meshes.coarse, &meshes.fine}, std::pair{&meshes.fine, &meshes.coarse},
                                   std::pair{&meshes.coarse, &half_moved}}) {
      const FrontSolution source = random_front(p, *from, 31 + p);
      const FrontSolution moved = transfer_front(*from, source, *to, matching_triangles(*from, *to));
      const State before = integral(*from, source), after = integral(*to, moved);
      for (int a = 0; a < 5; ++a)
        EXPECT_NEAR(after[a], before[a], 1e-12 * std::abs(before[a])) << "p = " << p << ", component " << a;
    }
}

TEST(FrontTransfer, L2NormNeverGrowsAndShrinksForAFieldOutsideTheTargetSpace) {
  const NonNestedPair meshes;
  const Mesh half_moved = perturbed(meshes.coarse, 8, 4, 0.2, 23, [](const Point& x) { return x.x() > 1.0; });
  for (int p = 1; p <= 3; ++p)
    for (unsigned seed = 1; seed <= 3; ++seed)
      for (const auto& [from, to] : {std::pair{&meshes.coarse, &meshes.fine}, std::pair{&meshes.fine, &meshes.coarse},
                                     std::pair{&meshes.coarse, &half_moved}}) {
        const FrontSolution source = random_front(p, *from, 100 * seed + p);
        const FrontSolution moved = transfer_front(*from, source, *to, matching_triangles(*from, *to));
        const double before = norm_squared(*from, source), after = norm_squared(*to, moved);
        // A random broken field is in none of the target spaces: strictly less.
        EXPECT_LT(after, 0.99 * before) << "p = " << p << ", seed " << seed;
      }
  // A field of the target space keeps its norm (the projection is the identity there).
  const auto field = polynomial_field(2);
  FrontSolution source(2, meshes.coarse.triangle_count());
  source.project(meshes.coarse, field);
  const FrontSolution moved = transfer_front(meshes.coarse, source, meshes.fine, no_match(meshes.fine));
  EXPECT_NEAR(norm_squared(meshes.fine, moved), norm_squared(meshes.coarse, source),
              1e-12 * norm_squared(meshes.coarse, source));
}

TEST(FrontTransfer, MatchingTrianglesFindsEveryTriangleOfAShuffledCopy) {
  const Mesh original = perturbed(rectangle(9, 5), 9, 5, 0.2, 41);
  // Vertices and triangles in a shuffled order, each triangle's vertices rotated.
  std::mt19937_64 rng(43);
  std::vector<int> vertex_order(original.vertex_count()), triangle_order(original.triangle_count());
  std::iota(vertex_order.begin(), vertex_order.end(), 0);
  std::iota(triangle_order.begin(), triangle_order.end(), 0);
  std::shuffle(vertex_order.begin(), vertex_order.end(), rng);
  std::shuffle(triangle_order.begin(), triangle_order.end(), rng);
  std::vector<int> new_index(original.vertex_count());
  Mesh shuffled;
  for (std::size_t v = 0; v < vertex_order.size(); ++v) {
    shuffled.vertices.push_back(original.vertices[static_cast<std::size_t>(vertex_order[v])]);
    new_index[static_cast<std::size_t>(vertex_order[v])] = static_cast<int>(v);
  }
  for (int t : triangle_order) {
    auto tri = original.triangles[static_cast<std::size_t>(t)];
    for (int& v : tri) v = new_index[static_cast<std::size_t>(v)];
    std::rotate(tri.begin(), tri.begin() + t % 3, tri.end());
    shuffled.triangles.push_back(tri);
  }
  build_topology(shuffled, {});
  EXPECT_EQ(matching_triangles(original, shuffled), triangle_order);

  // Moving the interior vertices right of x = 1 unmatches exactly the
  // triangles touching one of them.
  const Mesh half_moved = perturbed(original, 9, 5, 0.2, 47, [](const Point& x) { return x.x() > 1.0; });
  const auto match = matching_triangles(original, half_moved);
  for (std::size_t t = 0; t < half_moved.triangle_count(); ++t) {
    const auto& tri = original.triangles[t];
    const bool moved = std::any_of(tri.begin(), tri.end(), [&](int v) {
      return original.vertices[static_cast<std::size_t>(v)] != half_moved.vertices[static_cast<std::size_t>(v)];
    });
    EXPECT_EQ(match[t], moved ? -1 : static_cast<int>(t)) << "triangle " << t;
  }
  // Two rectangles of other subdivisions share no triangle.
  const auto none = matching_triangles(rectangle(8, 4), rectangle(11, 7));
  EXPECT_EQ(std::count(none.begin(), none.end(), -1), static_cast<std::ptrdiff_t>(none.size()));
}

TEST(FrontTransfer, InconsistentInputIsRejected) {
  const NonNestedPair meshes;
  const FrontSolution source(2, meshes.coarse.triangle_count());
  const auto match = matching_triangles(meshes.coarse, meshes.fine);
  // A front of another mesh.
  EXPECT_THROW(transfer_front(meshes.coarse, FrontSolution(2, meshes.fine.triangle_count()), meshes.fine, match),
               std::invalid_argument);
  // One match too few or too many.
  EXPECT_THROW(transfer_front(meshes.coarse, source, meshes.fine, std::vector<int>(match.begin(), match.end() - 1)),
               std::invalid_argument);
  EXPECT_THROW(transfer_front(meshes.coarse, source, meshes.fine, no_match(meshes.coarse)), std::invalid_argument);
  // A match that is no source triangle, below -1, or a triangle with other vertices.
  for (const int wrong : {static_cast<int>(meshes.coarse.triangle_count()), -2, 0}) {
    auto bad = match;
    bad[3] = wrong;
    EXPECT_THROW(transfer_front(meshes.coarse, source, meshes.fine, bad), std::invalid_argument) << wrong;
  }
}

}  // namespace
}  // namespace sdgfrac::sdg
