#include "components/mechanical/torque_source.hpp"
