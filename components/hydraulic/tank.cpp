#include "components/hydraulic/tank.hpp"

namespace hydromech::hydraulic {

Tank::Tank(const core::Parameters& p) : Component(p), p_(p.Real("p")) {}

void Tank::Start(double* y, double*) const { y[0] = p_; }

}  // namespace hydromech::hydraulic
