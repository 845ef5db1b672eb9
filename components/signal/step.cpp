#include "components/signal/step.hpp"
