#include "components/sensor/pressure.hpp"
