#include "components/sensor/angular_velocity.hpp"
