#include "cellbreak/meshes/sample_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bond_list.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "cellbreak/meshes/quantity_range.hpp"
#include "cellbreak/meshes/sample_validation.hpp"
#include "clipped_voronoi.hpp"
#include "short_edge_collapse.hpp"

namespace cellbreak::meshes {

namespace {

using detail::StretchedPolygon;
using detail::Tessellation;

// Calibration goals, well inside the tolerances of docs/design.md (3 % on eta, 1 % on the
// total bond length) so that a sample meets them with margin.
constexpr double kEtaGoal = 0.005;
constexpr double kBondGoal = 0.005;
constexpr double kCollapseFraction = 0.01;  // docs/meshes.md, Generation 5
constexpr int kMaxEvaluations = 24;
constexpr int kMaxStretchSteps = 6;

// Uniform in [0, 1) from the top 53 bits: std::uniform_real_distribution is not
// specified bit for bit across standard libraries.
double unit_uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// The first n points of the configuration's stream, uniform in the regular polygon
// (rejection from its bounding square), stretched by s: uniform in the stretched domain.
// A larger n extends the same stream, so every N and every s start from the same points.
std::vector<Vec2> initial_seeds(const GeneratorParameters& p, const StretchedPolygon& polygon,
                                int n) {
  std::seed_seq sequence{static_cast<std::uint32_t>(p.seed & 0xffffffffu),
                         static_cast<std::uint32_t>(p.seed >> 32),
                         static_cast<std::uint32_t>(p.configuration), 0x63656c6cu};
  std::mt19937_64 rng(sequence);
  std::vector<Vec2> seeds;
  seeds.reserve(static_cast<std::size_t>(n));
  const double r = polygon.radius;
  // The polygon fills ~pi/4 of its square, so ~1.3 n draws are needed; the cap turns a
  // degenerate polygon (no interior at this scale) into an error instead of a hang.
  const std::int64_t max_draws = 1000 * static_cast<std::int64_t>(n) + 1000;
  std::int64_t draws = 0;
  while (static_cast<int>(seeds.size()) < n) {
    if (++draws > max_draws) {
      throw InputError("sample parameters: diameter: no room for " + std::to_string(n) +
                       " seeds in the boundary polygon after " + std::to_string(max_draws) +
                       " draws (degenerate disk)");
    }
    const Vec2 u{r * (2.0 * unit_uniform(rng) - 1.0), r * (2.0 * unit_uniform(rng) - 1.0)};
    if (detail::strictly_inside_unit_polygon(polygon, u)) {
      seeds.push_back({polygon.stretch * u.x, u.y});
    }
  }
  return seeds;
}

struct Candidate {
  int n_cells = 0;
  double stretch = 1.0;
  Tessellation tessellation;
  double eta = 1.0;
  double bond_length = 0.0;
};

// eta = mean(L) / mean(h) with L = sqrt(12 n1.J.n1 / A), h = sqrt(12 n2.J.n2 / A) of each
// cell, n1 and n2 the principal axes of the sample (of the sum of the cells' J), so exact
// for aligned rectangles. Each cell's own eigenvalues (the per-cell reading of eta)
// would give eta ~ 1.1 for an unstretched CVT, whose cells are irregular pentagons to
// heptagons, so that eta = 1 could not be reached; the sample's axes give 1.00.
double measured_eta(const Tessellation& t) {
  std::vector<SecondMoment> moments;
  std::vector<double> areas;
  SecondMoment total;
  std::vector<Vec2> polygon;
  for (const auto& cell : t.cells) {
    polygon.clear();
    for (int v : cell) polygon.push_back(t.vertices[static_cast<std::size_t>(v)]);
    moments.push_back(second_moment(polygon));
    areas.push_back(signed_area(polygon));
    total.jxx += moments.back().jxx;
    total.jyy += moments.back().jyy;
    total.jxy += moments.back().jxy;
  }
  const double angle = 0.5 * std::atan2(2.0 * total.jxy, total.jxx - total.jyy);
  const Vec2 n1{std::cos(angle), std::sin(angle)};
  const Vec2 n2{-n1.y, n1.x};
  const auto along = [](const SecondMoment& j, Vec2 n) {
    return j.jxx * n.x * n.x + 2.0 * j.jxy * n.x * n.y + j.jyy * n.y * n.y;
  };
  double long_sum = 0.0;
  double short_sum = 0.0;
  for (std::size_t c = 0; c < moments.size(); ++c) {
    long_sum += std::sqrt(12.0 * std::max(along(moments[c], n1), 0.0) / areas[c]);
    short_sum += std::sqrt(12.0 * std::max(along(moments[c], n2), 0.0) / areas[c]);
  }
  return long_sum / short_sum;
}

double interior_edge_length(const Tessellation& t) {
  double total = 0.0;
  for (const Bond& b : detail::build_bond_list(t.vertices, t.cells)) total += b.length;
  return total;
}

Candidate evaluate(const GeneratorParameters& p, int n, double stretch) {
  const StretchedPolygon polygon =
      detail::make_stretched_polygon(0.5 * p.diameter, stretch, p.boundary_segments);
  std::vector<Vec2> seeds = initial_seeds(p, polygon, n);
  seeds = detail::lloyd_relaxation(std::move(seeds), polygon, p.lloyd_iterations);
  Candidate c;
  c.n_cells = n;
  c.stretch = stretch;
  c.tessellation = detail::clipped_voronoi_tessellation(seeds, polygon);
  detail::collapse_short_edges(c.tessellation, kCollapseFraction);
  c.eta = measured_eta(c.tessellation);
  c.bond_length = interior_edge_length(c.tessellation);
  return c;
}

// Cells of the stretched CVT are near-isotropic, so eta ~ s; the stretched domain has
// s times the area, so at fixed N the edges grow like sqrt(s) and the map x -> x/s shrinks
// them by about (1 + 1/s)/2 on average: B ~ sqrt(N s)(1 + 1/s)/2, equal to the reference
// B for N = N0 4 s / (1 + s)^2.
int cells_for_stretch(int n_reference, double stretch) {
  const double n = n_reference * 4.0 * stretch / ((1.0 + stretch) * (1.0 + stretch));
  return std::max(4, static_cast<int>(std::lround(n)));
}

// Stretch at fixed N: secant on log(eta) against log(s), started with the slope 1 of
// eta ~ s, kept inside the bracket of the evaluations below and above the target (a
// bisection when the secant leaves it: eta(s) has small jumps where Lloyd's iterations
// settle into another arrangement). Appends every evaluation to `tried`.
void calibrate_stretch(const GeneratorParameters& p, int n, double start,
                       std::vector<Candidate>& tried, int& evaluations) {
  const double log_target = std::log(p.eta);
  std::optional<double> lo;  // log s with eta below the target
  std::optional<double> hi;  // log s with eta above the target
  double x = std::log(std::max(start, 1.0));
  std::optional<std::pair<double, double>> previous;  // (log s, log eta)
  for (int k = 0; k < kMaxStretchSteps && evaluations < kMaxEvaluations; ++k) {
    tried.push_back(evaluate(p, n, std::exp(x)));
    ++evaluations;
    const Candidate& c = tried.back();
    const double y = std::log(c.eta);
    if (std::abs(y - log_target) < kEtaGoal) return;
    if (y < log_target) {
      lo = lo ? std::max(*lo, x) : x;
    } else {
      hi = hi ? std::min(*hi, x) : x;
    }
    double slope = 1.0;
    if (previous && std::abs(x - previous->first) > 1e-9) {
      slope = std::clamp((y - previous->second) / (x - previous->first), 0.3, 3.0);
    }
    previous = std::pair{x, y};
    double next = std::max(x + (log_target - y) / slope, 0.0);
    if (lo && hi) {
      if (*hi - *lo < 1e-6) return;
      if (!(next > *lo && next < *hi)) next = 0.5 * (*lo + *hi);
    }
    if (std::abs(next - x) < 1e-9) return;
    x = next;
  }
}

// How far a candidate is from both goals, in units of the goals.
double miss(const Candidate& c, double eta_target, double reference_bond_length) {
  return std::max(std::abs(c.eta / eta_target - 1.0) / kEtaGoal,
                  std::abs(c.bond_length / reference_bond_length - 1.0) / kBondGoal);
}

// The stretch for the target eta, then N from the sqrt(N) scaling of the total bond length,
// the stretch again at the new N, and so on until both goals hold, N runs out of untried
// neighbours or the evaluation budget is spent. Every candidate is kept; the closest to
// both goals wins.
Candidate calibrate(const GeneratorParameters& p, Candidate reference) {
  if (p.eta <= reference.eta) return reference;  // no stretch s >= 1 gets closer
  const double b0 = reference.bond_length;
  std::vector<Candidate> tried;
  std::vector<int> visited;
  int evaluations = 0;
  double stretch = p.eta / reference.eta;
  int n = cells_for_stretch(p.n_reference, stretch);
  while (evaluations < kMaxEvaluations) {
    visited.push_back(n);
    const std::size_t first = tried.size();
    calibrate_stretch(p, n, stretch, tried, evaluations);
    std::size_t best = first;
    for (std::size_t i = first; i < tried.size(); ++i) {
      if (std::abs(std::log(tried[i].eta / p.eta)) < std::abs(std::log(tried[best].eta / p.eta))) {
        best = i;
      }
    }
    const Candidate& c = tried[best];
    const double ratio = c.bond_length / b0;
    if (std::any_of(tried.begin() + static_cast<std::ptrdiff_t>(first), tried.end(),
                    [&](const Candidate& t) { return miss(t, p.eta, b0) < 1.0; })) {
      break;
    }
    const auto seen = [&](int m) {
      return std::find(visited.begin(), visited.end(), m) != visited.end();
    };
    int next = n;
    if (std::abs(ratio - 1.0) >= kBondGoal) {
      next = static_cast<int>(std::lround(n / (ratio * ratio)));
      // Each N is another arrangement, so B(N) is noisy at the scale of one cell: when the
      // scaling points back to an N already tried, try the next ones on the same side.
      const int step = ratio > 1.0 ? -1 : 1;
      if (next == n) next += step;
      int shifted = next;
      while (seen(shifted) && std::abs(shifted - next) < 2) shifted += step;
      next = shifted;
    } else {
      // B is right but eta(s) jumps over the target at this N: a neighbouring N is another
      // arrangement with the same B to within a cell.
      for (const int m : {n + 1, n - 1, n + 2, n - 2}) {
        if (!seen(m)) {
          next = m;
          break;
        }
      }
    }
    if (next < 4 || seen(next)) break;
    stretch = c.stretch;
    n = next;
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < tried.size(); ++i) {
    if (miss(tried[i], p.eta, b0) < miss(tried[best], p.eta, b0)) best = i;
  }
  return std::move(tried[best]);
}

}  // namespace

void validate_generator_parameters(const GeneratorParameters& p, const std::string& source) {
  require_in_range(p.eta, ranges::eta, source, "eta");
  require_in_range(p.configuration, ranges::configuration, source, "configuration");
  require_in_range(p.theta_deg, ranges::theta_deg, source, "theta");
  require_in_range(p.n_reference, ranges::n_reference, source, "cells");
  require_in_range(p.diameter, ranges::diameter, source, "diameter");
  require_in_range(p.lloyd_iterations, ranges::lloyd_iterations, source, "lloyd");
  require_in_range(p.boundary_segments, ranges::boundary_segments, source, "boundary segments");
  validate_material(p.material, source);
  validate_loading(p.loading, source);
}

Sample generate_sample(const GeneratorParameters& parameters) {
  validate_generator_parameters(parameters, "sample parameters");
  Candidate reference = evaluate(parameters, parameters.n_reference, 1.0);
  const double reference_bond_length = reference.bond_length;
  Candidate chosen = calibrate(parameters, std::move(reference));
  Tessellation& t = chosen.tessellation;

  // Rotation by theta about the centre, clockwise, so that the long axes lie at
  // pi/2 - theta from the x axis as in the paper (exactly the identity at theta = 0).
  Sample sample;
  sample.diameter = parameters.diameter;
  if (parameters.theta_deg != 0.0) {
    const double angle = -parameters.theta_deg * std::numbers::pi / 180.0;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    for (Vec2& v : t.vertices) v = {c * v.x - s * v.y, s * v.x + c * v.y};
  }
  sample.vertices = std::move(t.vertices);
  sample.cells = std::move(t.cells);
  for (std::size_t c = 0; c < sample.cells.size(); ++c) {
    if (!is_strictly_convex_ccw(cell_polygon(sample, static_cast<int>(c)),
                                detail::kConvexityMargin)) {
      throw std::logic_error("sample generator: cell " + std::to_string(c) +
                             " is not strictly convex after the short-edge collapse");
    }
  }
  sample.bonds = detail::build_bond_list(sample.vertices, sample.cells);

  Generation& g = sample.generation;
  g.eta_target = parameters.eta;
  g.eta_measured = chosen.eta;
  g.stretch = chosen.stretch;
  g.seed = parameters.seed;
  g.configuration = parameters.configuration;
  g.theta_deg = parameters.theta_deg;
  g.n_reference = parameters.n_reference;
  g.n_cells = chosen.n_cells;
  g.lloyd_iterations = parameters.lloyd_iterations;
  g.boundary_segments = parameters.boundary_segments;
  g.total_bond_length = 0.0;
  for (const Bond& b : sample.bonds) g.total_bond_length += b.length;
  g.reference_bond_length = reference_bond_length;
  sample.material = parameters.material;
  sample.loading = parameters.loading;
  return sample;
}

}  // namespace cellbreak::meshes
