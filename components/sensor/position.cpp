#include "components/sensor/position.hpp"
