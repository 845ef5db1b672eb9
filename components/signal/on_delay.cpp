#include "components/signal/on_delay.hpp"
