#include "components/signal/saturation.hpp"

#include "components/signal/periodic.hpp"

namespace hydromech::signal {

Saturation::Saturation(const core::Parameters& p)
    : Component(p), lower_(p.Get(kLowerLimit)), upper_(p.Get(kUpperLimit)) {
  if (!(lower_ < upper_)) p.Fail(kUpperLimit, "must be above lower");
}

double Saturation::OutputNominal(int) const { return LimitNominal(lower_, upper_); }

}  // namespace hydromech::signal
