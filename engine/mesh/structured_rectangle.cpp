// Structured triangle meshes of rectangles, for verification problems.
#include <stdexcept>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::mesh {

Mesh structured_rectangle(double x0, double y0, double width, double height, int nx, int ny) {
  if (nx < 1 || ny < 1 || !(width > 0) || !(height > 0))
    throw std::invalid_argument("structured_rectangle: needs nx, ny >= 1 and positive sides");
  Mesh mesh;
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.vertices.emplace_back(x0 + width * i / nx, y0 + height * j / ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {  // diagonal a-c
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      } else {  // diagonal b-d
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({b, c, d});
      }
    }
  build_topology(mesh, {});
  return mesh;
}

}  // namespace sdgfrac::mesh
