#include "components/mechanical/disc_spring_stack.hpp"

#include <numbers>

#include "components/mechanical/preload.hpp"

namespace hydromech::mechanical {

DiscSpringStack::DiscSpringStack(const core::Parameters& p)
    : Component(p),
      t_(p.Get(kT)),
      h0_(p.Get(kH0)),
      h_(h0_ / t_),
      nd_(p.Get(kNd)),
      wR_(p.Get(kWR)),
      v_eps_(p.Get(kVEps)),
      hysteresis_(wR_ > 0.0 && p.Get(kFrictionModel) == "hysteresis"),
      s_eps_(p.Get(kSEps)) {
  const double E = p.Get(kE), nu = p.Get(kNu), Do = p.Get(kDo), Di = p.Get(kDi);
  if (!(Di < Do)) p.Fail(kDi, "must be smaller than Do");
  if (hysteresis_) phi_ = AddVariable({"phi", "1", "friction direction state (+1 compressing, -1 extending)", 1.0});
  const double d = Do / Di;
  alpha_ = (1.0 / std::numbers::pi) * std::pow((d - 1.0) / d, 2) / ((d + 1.0) / (d - 1.0) - 2.0 / std::log(d));
  coefficient_ = 4.0 * E * std::pow(t_, 4) / ((1.0 - nu * nu) * alpha_ * Do * Do);

  // The rising branch of one disc ends at the flat position s = h0 or, for h0/t > sqrt(2),
  // earlier at the force maximum where (3.134) vanishes.
  double s_max = h0_;
  std::string limit = "the discs are flat";
  if (h0_ * h0_ > 2.0 * t_ * t_) {
    s_max = h0_ - std::sqrt((h0_ * h0_ - 2.0 * t_ * t_) / 3.0);
    limit = "the force maximum of a disc with h0/t > sqrt(2)";
  }
  const double S_max = nd_ * s_max;
  limit += " at S = " + std::to_string(S_max * 1e3) + " mm";
  s_pre_ = PreloadDeflection(p, kSPre, kFPre, [this](const auto& S) { return StackForce(S); }, 0.0, S_max, limit);
  if (s_pre_ > nd_ * h0_) p.Fail(kSPre, "the stack is flat at S = Nd h0 = " + std::to_string(nd_ * h0_) + " m");
}

}  // namespace hydromech::mechanical
