#pragma once
// The fields of a flat front for output (docs/store.md, "Field snapshots"):
// velocity, strain, stress and the two energy densities, at three kinds of
// points of the front polynomials (front_solution.hpp):
//   cell   - per triangle, the average over the triangle (exact: quadrature
//            of degree 2p, so the energy densities are averages of e too);
//   corner - per triangle corner, the triangle's own polynomial at that
//            vertex (the DG fields jump across edges, so a vertex has one
//            value per triangle around it);
//   vertex - per mesh vertex, the area-weighted mean of the corner states
//            over the vertex's star: the stress that nucleation compares to
//            the strength (fracture::vertex_stress). Its energy densities
//            are those of the mean state.
// Strain eps = S sigma (plane strain, eps_xy the tensor component), strain
// energy density sigma : S sigma / 2 and kinetic energy density rho |v|^2 / 2
// (elastic_state.hpp) [J/m^3], of the total stress (in-situ state included).
// Cost: one pass over the triangles; call it on flat fronts only.
#include <cstddef>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/elastic_state.hpp"
#include "sdgfrac/sdg/front_solution.hpp"

namespace sdgfrac::sdg {

/// Field values at `rows()` points, flat row-major.
struct PointFields {
  std::vector<double> velocity;                ///< rows x 2 (v_x, v_y) [m/s]
  std::vector<double> strain;                  ///< rows x 3 (eps_xx, eps_yy, eps_xy)
  std::vector<double> stress;                  ///< rows x 3 (sigma_xx, sigma_yy, sigma_xy) [Pa]
  std::vector<double> strain_energy_density;   ///< rows [J/m^3]
  std::vector<double> kinetic_energy_density;  ///< rows [J/m^3]

  std::size_t rows() const { return strain_energy_density.size(); }
  /// Appends the fields of state q: strain S sigma and the energy densities of q.
  void append(const ElasticMedium& medium, const State& q);
  /// Appends velocity, stress and strain of q with given energy densities.
  void append(const ElasticMedium& medium, const State& q, double strain_energy, double kinetic_energy);
};

struct FrontFields {
  PointFields cell;    ///< one row per triangle
  PointFields corner;  ///< row 3 t + i: vertex i of triangle t
  PointFields vertex;  ///< one row per mesh vertex (star average)
};

/// The fields of the current flat front.
FrontFields front_fields(const mesh::Mesh& mesh, const FrontSolution& front, const ElasticMedium& medium);

}  // namespace sdgfrac::sdg
