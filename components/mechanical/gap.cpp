#include "components/mechanical/gap.hpp"
