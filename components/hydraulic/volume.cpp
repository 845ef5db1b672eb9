#include "components/hydraulic/volume.hpp"

namespace hydromech::hydraulic {

Volume::Volume(const core::Parameters& p)
    : Component(p), V_(p.Real("V")), p0_(p.Real("p0")), fluid_(p.fluid()) {
  if (V_ <= 0.0) p.Fail("V", "must be positive");
}

void Volume::Start(double* y, double*) const { y[0] = p0_; }  // NaN when not given: no opinion

}  // namespace hydromech::hydraulic
