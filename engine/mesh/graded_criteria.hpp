#pragma once
// Private to the mesh layer: the constrained Delaunay triangulation of CGAL
// that the meshers refine, and their criteria (a minimum angle and the local
// target size h(x) of target_edge_length()).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_criteria_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <utility>

#include "sdgfrac/mesh/wellbore_mesh.hpp"

namespace sdgfrac::mesh::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using Fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using CgalPoint = CDT::Point;

/// Mesh criteria: sin^2 of the smallest angle above a bound, and longest edge
/// below the local target size h(x) at the triangle's centroid. Same scheme
/// as CGAL's Delaunay_mesh_size_criteria_2, with a size field instead of a
/// constant bound.
class GradedCriteria : public CGAL::Delaunay_mesh_criteria_2<CDT> {
 public:
  using Base = CGAL::Delaunay_mesh_criteria_2<CDT>;

  GradedCriteria(double squared_sine_bound, const WellboreGeometry& g, const MeshOptions& m)
      : Base(squared_sine_bound), geometry_(&g), options_(&m) {}

  struct Quality : std::pair<double, double> {  // (squared min sine, squared size ratio)
    Quality() = default;
    Quality(double sine, double size) : std::pair<double, double>(sine, size) {}
    double sine() const { return first; }
    double size() const { return second; }
    bool operator<(const Quality& q) const {  // this is refined before q
      if (size() > 1) return q.size() > 1 ? size() > q.size() : true;
      if (q.size() > 1) return false;
      return sine() < q.sine();
    }
  };

  class Is_bad {
   public:
    Is_bad(double bound, const WellboreGeometry* g, const MeshOptions* m) : bound_(bound), g_(g), m_(m) {}

    CGAL::Mesh_2::Face_badness operator()(const Quality& q) const {
      if (q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < bound_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

    CGAL::Mesh_2::Face_badness operator()(const CDT::Face_handle& fh, Quality& q) const {
      const CgalPoint& pa = fh->vertex(0)->point();
      const CgalPoint& pb = fh->vertex(1)->point();
      const CgalPoint& pc = fh->vertex(2)->point();
      double l[3] = {CGAL::to_double(CGAL::squared_distance(pb, pc)), CGAL::to_double(CGAL::squared_distance(pc, pa)),
                     CGAL::to_double(CGAL::squared_distance(pa, pb))};
      std::sort(l, l + 3);
      Point centroid((pa.x() + pb.x() + pc.x()) / 3, (pa.y() + pb.y() + pc.y()) / 3);
      double h = target_edge_length(*g_, *m_, centroid);
      q.second = l[2] / (h * h);
      if (q.size() > 1) {
        q.first = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      double area2 = 2 * CGAL::to_double(CGAL::area(pa, pb, pc));
      q.first = area2 * area2 / (l[2] * l[1]);  // sin^2 of the angle between the two longest edges
      return q.sine() < bound_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    double bound_;
    const WellboreGeometry* g_;
    const MeshOptions* m_;
  };

  Is_bad is_bad_object() const { return Is_bad(this->bound(), geometry_, options_); }

 private:
  const WellboreGeometry* geometry_;
  const MeshOptions* options_;
};

}  // namespace sdgfrac::mesh::detail
