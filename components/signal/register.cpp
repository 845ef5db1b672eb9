#include "components/register.hpp"
#include "components/signal/constant.hpp"
#include "components/signal/step.hpp"
#include "components/signal/table.hpp"

namespace hydromech {

void RegisterSignal(core::Registry& r) {
  r.Add<signal::Constant>();
  r.Add<signal::Step>();
  r.Add<signal::Table>();
}

}  // namespace hydromech
