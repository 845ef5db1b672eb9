#include "components/signal/product.hpp"
