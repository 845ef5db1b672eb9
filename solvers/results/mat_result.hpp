#pragma once
// MAT results (libmatio, docs/results.md "MAT"): `load run.mat` in MATLAB or Octave gives
//   time           n x 1 double
//   <variable>     n x 1 double per column, named by VariableNames (stand.lining.F -> stand_lining_F)
//   meta           1 x 1 struct: the texts (char) and lists (n x 1 cell of char) of
//                  LayOutMetadata (variables, names, units give the column order), and
//                  meta.solver, a struct of the solver statistics (double) with the cells
//                  warnings and settled
// Text is written as UTF-16 characters, as MATLAB stores them.
#include <memory>
#include <string>
#include <vector>

#include "solvers/results/result_writer.hpp"

namespace hydromech::solvers {

/// Throws core::InputError when the file cannot be created.
std::unique_ptr<ResultWriter> OpenMatResult(const std::string& path, const std::vector<ResultColumn>& columns,
                                            MatVersion version);

}  // namespace hydromech::solvers
