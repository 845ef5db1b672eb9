#include "components/signal/and.hpp"
