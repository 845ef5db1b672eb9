#include "components/signal/sine.hpp"
