#include "components/signal/comparator.hpp"

namespace hydromech::signal {

namespace {

// The band [off, on] from either parameterisation (the core checked that one is given).
std::pair<double, double> Band(const core::Parameters& p) {
  if (p.Given(Comparator::kThreshold)) {
    const double c = p.Get(Comparator::kThreshold), h = p.Get(Comparator::kHysteresis);
    return {c - 0.5 * h, c + 0.5 * h};
  }
  if (p.Given(Comparator::kHysteresis)) p.Fail(Comparator::kHysteresis, "goes with threshold, not with on and off");
  const double off = p.Get(Comparator::kOff), on = p.Get(Comparator::kOn);
  if (on < off) p.Fail(Comparator::kOn, "must not be below off");
  return {off, on};
}

}  // namespace

Comparator::Comparator(const core::Parameters& p) : Component(p), invert_(p.Get(kInvert) == 1) {
  const auto [off, on] = Band(p);
  middle_ = 0.5 * (on + off);
  half_band_ = 0.5 * (on - off);
}

}  // namespace hydromech::signal
