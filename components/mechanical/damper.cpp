#include "components/mechanical/damper.hpp"
