#include "components/signal/or.hpp"
