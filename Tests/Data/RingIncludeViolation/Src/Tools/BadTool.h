// Test data for Make/checkIncludes.cmake: a host header that breaks the host ring's rule (line 3).
#pragma once
#include "Simulation/World/Thing.h"
