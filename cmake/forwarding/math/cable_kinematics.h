#pragma once
// include/slung/math/cable_kinematics.h, installed through 0.2.x and removed in 0.3:
// the header is the plant layer's. Include "slung/plant/cable_kinematics.h" and link
// Slung::plant.
#include "slung/plant/cable_kinematics.h"
