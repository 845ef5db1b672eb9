#include "components/brake/disc.hpp"

namespace hydromech::brake {

Disc::Disc(const core::Parameters& p) : Component(p), w_eps_(p.Real("w_eps")) {
  const double DB = p.Real("DB"), wl = p.Real("wl");
  if (!(DB > wl)) p.Fail("DB", "the disc diameter must exceed the lining width wl");
  if (!(w_eps_ > 0.0)) p.Fail("w_eps", "must be positive");
  lever_ = 2.0 * p.Real("mu") * (DB - wl) / 2.0;
}

}  // namespace hydromech::brake
