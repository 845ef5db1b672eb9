#include "components/signal/constant.hpp"
