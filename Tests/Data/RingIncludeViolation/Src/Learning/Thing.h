// Test data for Make/checkIncludes.cmake: a Learning header; Learning may include Simulation.
#pragma once
#include "Simulation/World/Thing.h"
