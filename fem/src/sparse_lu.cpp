// KLU's long-integer interface. The compressed rows of A are the compressed columns of A^T,
// so A x = b is KLU's transposed solve of what it factors.
#include "sparse_lu.hpp"

#include <klu.h>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace cellbreak::fem {

static_assert(std::is_same_v<SuiteSparse_long, std::int64_t>, "KLU's long is not 64-bit");

struct SparseLu::Klu {
  klu_l_common common{};
  klu_l_symbolic* symbolic = nullptr;
  klu_l_numeric* numeric = nullptr;
};

SparseLu::SparseLu() : klu_(std::make_unique<Klu>()) {
  klu_l_defaults(&klu_->common);
}

SparseLu::~SparseLu() {
  free_numeric();
  free_symbolic();
}

void SparseLu::free_numeric() {
  if (klu_->numeric != nullptr) klu_l_free_numeric(&klu_->numeric, &klu_->common);
  klu_->numeric = nullptr;
}

void SparseLu::free_symbolic() {
  if (klu_->symbolic != nullptr) klu_l_free_symbolic(&klu_->symbolic, &klu_->common);
  klu_->symbolic = nullptr;
}

void SparseLu::analyse(const std::vector<std::size_t>& row_start,
                       const std::vector<unsigned int>& column) {
  free_numeric();
  free_symbolic();
  start_.assign(row_start.begin(), row_start.end());
  index_.assign(column.begin(), column.end());
  values_.assign(index_.size(), 0.0);
  const auto n = static_cast<SuiteSparse_long>(start_.size() - 1);
  klu_->symbolic = klu_l_analyze(n, start_.data(), index_.data(), &klu_->common);
  if (klu_->symbolic == nullptr)
    throw std::runtime_error("klu_l_analyze failed, status " + std::to_string(klu_->common.status));
}

// A refactorisation keeps the pivot sequence of the last fresh factorisation (no pivot
// search: the tangent changes at a few interface points at a time); when its pivots have
// degraded (KLU's rcond estimate, min |u_ii| / max |u_ii|, below 1e-3 of the fresh one's) or
// it fails, the matrix is factored afresh with partial pivoting.
void SparseLu::factorize(const std::vector<double>& values) {
  values_ = values;
  auto& c = klu_->common;
  if (klu_->numeric != nullptr &&
      klu_l_refactor(start_.data(), index_.data(), values_.data(), klu_->symbolic, klu_->numeric,
                     &c) == 1 &&
      klu_l_rcond(klu_->symbolic, klu_->numeric, &c) == 1 && c.rcond >= 1e-3 * fresh_rcond_)
    return;
  free_numeric();
  klu_->numeric = klu_l_factor(start_.data(), index_.data(), values_.data(), klu_->symbolic, &c);
  if (klu_->numeric == nullptr || c.status != KLU_OK) {
    free_numeric();
    throw std::runtime_error("klu_l_factor failed, status " + std::to_string(c.status));
  }
  klu_l_rcond(klu_->symbolic, klu_->numeric, &c);
  fresh_rcond_ = c.rcond;
  ++fresh_;
}

void SparseLu::solve(const std::vector<double>& b, std::vector<double>& x) {
  x = b;
  const auto n = static_cast<SuiteSparse_long>(x.size());
  if (klu_l_tsolve(klu_->symbolic, klu_->numeric, n, 1, x.data(), &klu_->common) != 1)
    throw std::runtime_error("klu_l_tsolve failed, status " + std::to_string(klu_->common.status));
}

}  // namespace cellbreak::fem
