// The interface and platen points in the grains' rigid motions (private to fem/): for every
// interface point (the face pairs' Gauss-Lobatto points, k = pair * n_face_points + q) the
// two grains and the lever of each grain's rotation at the point, and for every outer-face
// point its grain, lever and reference height. With them the displacement at a point is a
// linear map of its grain's three unknowns, u = (u_cx, u_cy) + theta lever, so the reduced
// path (docs/fem.md, "Rigid grains") assembles without finite-element evaluations. Made once.
#pragma once

#include <array>
#include <vector>

#include "discretisation.hpp"
#include "face_pairs.hpp"
#include "rigid_grains.hpp"

namespace cellbreak::fem {

using Lever = std::array<double, 2>;

struct RigidInterfacePoints {
  std::vector<unsigned int> grain0;  // by point k: side 0's grain
  std::vector<unsigned int> grain1;
  std::vector<Lever> lever0;  // at side 0's point q
  std::vector<Lever> lever1;  // at side 1's point match[q]
};

struct RigidPlatenPoints {
  unsigned int per_face = 0;
  std::vector<unsigned int> grain;  // by point, face * n_face_points + q
  std::vector<Lever> lever;
  std::vector<double> height;  // reference y
};

RigidInterfacePoints rigid_interface_points(const Discretisation& d, const RigidGrains& rigid,
                                            const std::vector<FacePair>& pairs);
RigidPlatenPoints rigid_platen_points(const Discretisation& d, const RigidGrains& rigid,
                                      const std::vector<OuterFace>& outer);

// The displacement at a point of grain g from the grains' unknowns x.
inline std::array<double, 2> rigid_displacement(const std::vector<double>& x, unsigned int g,
                                                const Lever& lever) {
  return {x[3 * g] + lever[0] * x[3 * g + 2], x[3 * g + 1] + lever[1] * x[3 * g + 2]};
}

}  // namespace cellbreak::fem
