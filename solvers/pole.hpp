#pragma once
// A pole of a linearised network (solvers/linear_analysis.hpp computes them) on its own,
// so that the metrics (solvers/metrics.hpp) can take poles without knowing the network.
#include <complex>

namespace hydromech::solvers {

using Complex = std::complex<double>;

struct Pole {
  Complex p;
  double f_n = 0.0;   // natural frequency |p| / (2 pi) [Hz]
  double zeta = 0.0;  // damping ratio -Re p / |p| (NaN for p = 0)
};

}  // namespace hydromech::solvers
