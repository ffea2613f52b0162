#pragma once
// include/slung/math/slung_load_measurement.h, installed through 0.2.x and removed in 0.3:
// the header is the plant layer's. Include "slung/plant/slung_load_measurement.h" and link
// Slung::plant.
#include "slung/plant/slung_load_measurement.h"
