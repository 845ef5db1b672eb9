#include "components/sensor/angle.hpp"
