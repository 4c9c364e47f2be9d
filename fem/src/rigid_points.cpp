// The interface and platen points' grains and levers, from deal.II's face quadrature points
// (the same points the face values of the projected path evaluate).
#include "rigid_points.hpp"

#include <deal.II/fe/fe_values.h>

namespace cellbreak::fem {

using namespace dealii;

RigidInterfacePoints rigid_interface_points(const Discretisation& d, const RigidGrains& rigid,
                                            const std::vector<FacePair>& pairs) {
  const unsigned int nq = d.face_quadrature.size();
  FEFaceValues<2> side0(d.mapping, d.fe, d.face_quadrature, update_quadrature_points);
  FEFaceValues<2> side1(d.mapping, d.fe, d.face_quadrature, update_quadrature_points);
  RigidInterfacePoints points;
  for (const auto& pair : pairs) {
    side0.reinit(pair.cell0, pair.face0);
    side1.reinit(pair.cell1, pair.face1);
    const unsigned int g0 = pair.cell0->material_id(), g1 = pair.cell1->material_id();
    for (unsigned int q = 0; q < nq; ++q) {
      points.grain0.push_back(g0);
      points.grain1.push_back(g1);
      points.lever0.push_back(rigid.lever_at(g0, side0.quadrature_point(q)));
      points.lever1.push_back(rigid.lever_at(g1, side1.quadrature_point(pair.match[q])));
    }
  }
  return points;
}

RigidPlatenPoints rigid_platen_points(const Discretisation& d, const RigidGrains& rigid,
                                      const std::vector<OuterFace>& outer) {
  const unsigned int nq = d.face_quadrature.size();
  FEFaceValues<2> boundary(d.mapping, d.fe, d.face_quadrature, update_quadrature_points);
  RigidPlatenPoints points;
  points.per_face = nq;
  for (const auto& face : outer) {
    boundary.reinit(face.cell, face.face);
    const unsigned int g = face.cell->material_id();
    for (unsigned int q = 0; q < nq; ++q) {
      points.grain.push_back(g);
      points.lever.push_back(rigid.lever_at(g, boundary.quadrature_point(q)));
      points.height.push_back(boundary.quadrature_point(q)[1]);
    }
  }
  return points;
}

}  // namespace cellbreak::fem
