#include "components/hydraulic/pressure_source.hpp"

namespace hydromech::hydraulic {

PressureSource::PressureSource(const core::Parameters& p) : Component(p), p_(p.Real("p")) {}

void PressureSource::Start(double* y, double*) const {
  if (!Connected(kIn)) y[kA] = p_;
}

}  // namespace hydromech::hydraulic
