// Anderson mixing (Walker & Ni's "type II" Anderson acceleration) of a fixed-point
// iteration x <- G(x): from the last `depth` pairs of iterates x_k and images g_k = G(x_k),
// the next iterate is g_k - dG gamma, where gamma minimises |f_k - dF gamma| over the
// differences dF, dG of the residuals f = g - x and of the images. The NLGS uses it on the
// impulses of a step whose sweeps have stalled: Gauss-Seidel on rigid cells glued at two
// points per bond contracts by 0.9998 per sweep there (docs/dem.md, "Anderson mixing"), and
// a few past sweeps span the slow directions. The small least-squares problem is solved
// through its normal equations (depth <= 16, in a fixed order: deterministic). Holds its
// history; reset() forgets it (a restart after a sweep that made the residual grow).
#pragma once

#include <span>
#include <vector>

namespace cellbreak::dem {

class AndersonMixer {
 public:
  AndersonMixer(int depth, std::size_t size);

  // `x`: the iterate the last sweep started from; `g`: where it ended (G(x)). On return g
  // holds the next iterate (unchanged when there is no history yet or the least-squares
  // problem is singular). Returns whether g was changed.
  bool mix(std::span<const double> x, std::span<double> g);
  void reset();

 private:
  int depth_;
  std::size_t size_;
  int count_ = 0;  // differences stored (<= depth_)
  int next_ = 0;   // ring slot of the next difference
  bool have_previous_ = false;
  std::vector<double> previous_f_, previous_g_;
  std::vector<double> df_, dg_;    // depth_ columns of size_, ring order
  std::vector<double> gram_;       // depth_ x depth_: dF_i . dF_j
  std::vector<double> f_;          // the current residual
  std::vector<double> a_, b_, c_;  // the normal equations' scratch
};

}  // namespace cellbreak::dem
