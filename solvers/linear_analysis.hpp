#pragma once
// Linear analysis of a network at an operating point (docs/linear-analysis.md):
// the descriptor system from the exact Jacobians,
//   E dx/dt = A x + B u,    y = C x + C_dot dx/dt + D u,
// with x the deviation of all network unknowns, E = dF/dy', A = -dF/dy; its
// finite poles; and the frequency response G(jw) = (C + jw C_dot)(jw E - A)^-1 B + D
// by a sparse complex factorisation (KLU, symbolic analysis once).
#include <complex>
#include <string>
#include <vector>

#include "core/network.hpp"
#include "solvers/pole.hpp"
#include "solvers/transient.hpp"

namespace hydromech::solvers {

struct DescriptorSystem {
  int n = 0;
  double t = 0.0;
  std::vector<double> y, yp;                                 // operating point
  std::vector<core::Network::Index> col_ptr, row_index;      // pattern of E and A (the network's)
  std::vector<double> E, A;                                  // values on the pattern
  std::vector<double> nominal;                               // variable scales (for conditioning)
  std::vector<std::vector<double>> B;                        // one column (length n) per input
  std::vector<std::vector<double>> C, C_dot;                 // one row (length n) per output
  std::vector<std::vector<double>> D;                        // [output][input]
  std::vector<std::string> input_names, output_names;
};

/// E and A at (t, y, yp); no inputs or outputs yet.
DescriptorSystem Linearize(const core::Network& net, double t, const std::vector<double>& y,
                           const std::vector<double>& yp);

/// The operating point: the steady state at t0 (at_time < 0), or the state at time
/// at_time of a simulation from t0 with the options' initialisation.
void OperatingPoint(const core::Network& net, const SimulationOptions& options, double at_time, double& t,
                    std::vector<double>& y, std::vector<double>& yp);

/// The B column of a signal used as input: the value of a signal node (a signal
/// output such as "u.y", or the signal input it drives) is perturbed additively in
/// its producer's equation. Returns false if `name` is not a signal.
bool SignalInputColumn(const core::Network& net, const std::string& name, const DescriptorSystem& sys,
                       std::vector<double>& b);

/// The C and C_dot rows of a probe (a variable, der(variable) or a through value).
void OutputRow(const core::Network& net, const core::Network::Probe& probe, const DescriptorSystem& sys, double scale,
               std::vector<double>& c, std::vector<double>& c_dot);

/// Finite poles (eigenvalues of the pencil (A, E)), sorted by |p|; of each complex
/// pair the one with Im p > 0. Reduces the index-1 DAE to an ODE on the differential
/// variables (QR of E's columns, elimination of the algebraic ones); falls back to the
/// generalised (QZ) eigenproblem when E's columns are rank deficient. Dense: for n up
/// to a few thousand. Throws SolverError if the reduction is singular.
std::vector<Pole> Poles(const DescriptorSystem& sys);

/// G[f][output][input] at the frequencies f [Hz] (f > 0).
std::vector<std::vector<std::vector<Complex>>> FrequencyResponse(const DescriptorSystem& sys,
                                                                  const std::vector<double>& f_hz);

/// Logarithmically spaced frequencies from f_min to f_max inclusive.
std::vector<double> LogFrequencies(double f_min, double f_max, int points);
/// Phases in degrees, unwrapped along the sequence (jumps of more than 180 degrees removed).
std::vector<double> UnwrappedPhaseDeg(const std::vector<Complex>& g);

}  // namespace hydromech::solvers
