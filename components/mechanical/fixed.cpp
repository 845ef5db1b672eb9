#include "components/mechanical/fixed.hpp"
