#pragma once
// The names a result's columns take in HDF5 (datasets) and MAT files (variables): valid
// MATLAB identifiers that h5py, MATLAB, Octave and pandas read as they are
// (docs/results.md, "Names").
#include <string>
#include <vector>

namespace hydromech::solvers {

/// One name per column, in order: every character outside [A-Za-z0-9_] becomes '_' ("der(" and
/// ")" too: "der(vol.a.p)" -> "der_vol_a_p", "stand.lining.F" -> "stand_lining_F"), runs of '_'
/// become one, leading and trailing '_' go; a name that does not start with a letter gets "x_"
/// in front (an empty one is "x"); at most 63 characters (MATLAB's namelengthmax). A name already taken (by an
/// earlier column, "time", "meta" or a MATLAB keyword) gets "_2", "_3", ... .
std::vector<std::string> VariableNames(const std::vector<std::string>& names);

}  // namespace hydromech::solvers
