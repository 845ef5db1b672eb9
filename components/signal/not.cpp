#include "components/signal/not.hpp"
