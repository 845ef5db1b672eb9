#include "components/mechanical/spring.hpp"
