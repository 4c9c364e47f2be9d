// The sparse LU of the reduced tangent (private to fem/): KLU (SuiteSparse) on compressed
// rows, its ordering (AMD) made once per sparsity pattern (the grains' couplings never
// change within a run), then numeric refactorisations on the pivot sequence of the last
// fresh factorisation while its pivots hold. KLU and not UMFPACK: at these sizes (a few
// thousand unknowns) UMFPACK's dense frontal kernels on the reference BLAS, with a fresh
// analysis per factorisation (deal.II's wrapper), cost several times KLU's left-looking
// refactorisation (docs/measurements.md, "FEM: rigid grains on the reduced path").
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace cellbreak::fem {

class SparseLu {
 public:
  SparseLu();
  ~SparseLu();
  SparseLu(const SparseLu&) = delete;
  SparseLu& operator=(const SparseLu&) = delete;

  // A new pattern: compressed rows (row_start has n + 1 entries, columns sorted per row).
  void analyse(const std::vector<std::size_t>& row_start, const std::vector<unsigned int>& column);
  // The numeric factorisation of the matrix with these values on the pattern; throws
  // std::runtime_error when KLU fails (e.g. a singular matrix).
  void factorize(const std::vector<double>& values);
  // x = A^-1 b with the last factorisation.
  void solve(const std::vector<double>& b, std::vector<double>& x);
  long fresh_factorizations() const { return fresh_; }

 private:
  struct Klu;
  void free_numeric();
  void free_symbolic();

  std::vector<std::int64_t> start_;
  std::vector<std::int64_t> index_;
  std::vector<double> values_;
  std::unique_ptr<Klu> klu_;
  double fresh_rcond_ = 0.0;  // of the last fresh factorisation
  long fresh_ = 0;
};

}  // namespace cellbreak::fem
