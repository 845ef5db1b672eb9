#include "components/hydraulic/flow_source.hpp"
