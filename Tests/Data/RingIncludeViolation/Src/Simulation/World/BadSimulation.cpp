// Test data for Make/checkIncludes.cmake: Simulation includes Learning by a relative path (line 3).
#include "Thing.h"
#include "../../Learning/Thing.h"
