// Making a sample (docs/meshes.md, Generation 1-7): seeded uniform seeds, centroidal
// Voronoi tessellation by Lloyd iterations inside the ellipse x^2/(sR)^2 + y^2/R^2 <= 1,
// affine map x -> x/s, stretch s calibrated by bisection so the measured eta hits the
// target, N chosen so the total bond length matches the eta = 1 reference within 1 %,
// clipping to the regular boundary polygon, short-edge collapse, rotation by theta, and
// the bond list. Same parameters -> bitwise the same Sample.
#pragma once

#include <cstdint>
#include <string>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes {

struct GeneratorParameters {
  double eta = 1.0;        // target inherent anisotropy (1 ... 10)
  int configuration = 0;   // configuration index, part of the seed
  double theta_deg = 0.0;  // loading angle
  int n_reference = 400;   // N0: cells of the eta = 1 reference sample
  double diameter = 0.05;  // m
  int lloyd_iterations = 50;
  int boundary_segments = 128;
  std::uint64_t seed = 1;
  Material material;
  Loading loading;
};

// Throws InputError("<source>: <quantity>: must be <range> (got x)") on the first
// parameter outside its range (quantity_range.hpp).
void validate_generator_parameters(const GeneratorParameters& parameters,
                                   const std::string& source);
// Validates (source "sample parameters"), then generates.
Sample generate_sample(const GeneratorParameters& parameters);

}  // namespace cellbreak::meshes
