#include "components/mechanical/force_source.hpp"
