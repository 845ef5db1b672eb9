#include "components/signal/sr_latch.hpp"
