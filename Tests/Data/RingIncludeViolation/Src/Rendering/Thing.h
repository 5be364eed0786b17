// Test data for Make/checkIncludes.cmake: a Rendering header; Rendering may include Simulation.
#pragma once
#include "Simulation/World/Thing.h"
