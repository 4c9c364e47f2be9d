// Generated samples shared by the meshes tests: each (N0, eta, theta, configuration) is
// generated once per test process (generation dominates the suite's run time). Tests only.
#pragma once

#include <map>
#include <tuple>

#include "cellbreak/meshes/sample_generator.hpp"

namespace cellbreak::testing {

inline const meshes::Sample& generated_sample(int n_reference, double eta, double theta_deg = 0.0,
                                              int configuration = 0) {
  static std::map<std::tuple<int, double, double, int>, meshes::Sample> cache;
  const auto key = std::tuple{n_reference, eta, theta_deg, configuration};
  auto found = cache.find(key);
  if (found == cache.end()) {
    meshes::GeneratorParameters p;
    p.n_reference = n_reference;
    p.eta = eta;
    p.theta_deg = theta_deg;
    p.configuration = configuration;
    found = cache.emplace(key, meshes::generate_sample(p)).first;
  }
  return found->second;
}

}  // namespace cellbreak::testing
