#pragma once
// Meshes and checks shared by the tent-pitching tests: deliberately poor
// triangulations (strong grading, shear, random distortion) and an
// independent slope computation.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::sdg::testing {

/// A structured nx x ny grid of the unit square mapped by
///   x = xi^grading + shear * eta,  y = eta,
/// split along one diagonal in every cell (so the shear makes obtuse
/// triangles), with interior vertices moved randomly by up to `jitter` of
/// the local spacing (seeded stream). grading = 3 makes the first column
/// ~ 3 nx^2 times narrower than the last: long slivers next to small cells.
inline mesh::Mesh poor_mesh(int nx, int ny, double grading, double shear, double jitter, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto xi = [&](int i) { return std::pow(double(i) / nx, grading); };
  mesh::Mesh m;
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      double x = xi(i), y = double(j) / ny;
      if (i > 0 && i < nx && j > 0 && j < ny) {
        const double dx = std::min(xi(i) - xi(i - 1), xi(i + 1) - xi(i));
        x += jitter * dx * unit(random);
        y += jitter * (1.0 / ny) * unit(random);
      }
      m.vertices.emplace_back(x + shear * y, y);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  mesh::build_topology(m, {});
  return m;
}

/// A uniform grid whose odd rows are shifted by half a cell, with rows
/// squashed to hy = hx / (2 aspect). In even rows the triangles are isosceles
/// with apex angle 2 atan(aspect) (127 degrees for aspect = 2); odd rows are
/// parallelograms cut along their long diagonal, with angles up to
/// 180 - atan(2 hy / hx) degrees (153 for aspect = 2).
inline mesh::Mesh obtuse_mesh(int nx, int ny, double aspect) {
  mesh::Mesh m;
  const double hx = 1.0 / nx, hy = hx / (2.0 * aspect);
  // Row j has nx + 1 vertices; odd rows are shifted by hx / 2 (the last
  // vertex stays on the right side so the domain is a polygon).
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      double x = i * hx;
      if (j % 2 == 1 && i > 0 && i < nx) x -= 0.5 * hx;
      m.vertices.emplace_back(x, j * hy);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  mesh::build_topology(m, {});
  return m;
}

/// |grad tau| on a triangle from the 2x2 system (x_j - x_0) . g = t_j - t_0,
/// independent of the pitching code's barycentric formulas.
inline double slope_by_linear_system(const mesh::Point& x0, const mesh::Point& x1, const mesh::Point& x2, double t0,
                                     double t1, double t2) {
  Eigen::Matrix2d A;
  A.row(0) = (x1 - x0).transpose();
  A.row(1) = (x2 - x0).transpose();
  const Eigen::Vector2d g = A.partialPivLu().solve(Eigen::Vector2d(t1 - t0, t2 - t0));
  return g.norm();
}

inline double largest_angle(const mesh::Mesh& m, int t) {
  double largest = 0.0;
  for (int i = 0; i < 3; ++i) {
    const mesh::Point& p = m.vertices[m.triangles[t][i]];
    const mesh::Point& a = m.vertices[m.triangles[t][(i + 1) % 3]];
    const mesh::Point& b = m.vertices[m.triangles[t][(i + 2) % 3]];
    largest = std::max(largest, std::acos(std::clamp((a - p).normalized().dot((b - p).normalized()), -1.0, 1.0)));
  }
  return largest;
}

}  // namespace sdgfrac::sdg::testing
