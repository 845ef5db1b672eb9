#include "components/signal/pulse.hpp"
