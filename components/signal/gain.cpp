#include "components/signal/gain.hpp"
