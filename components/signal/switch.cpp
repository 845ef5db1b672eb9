#include "components/signal/switch.hpp"
