// Test data for Make/checkIncludes.cmake: Apps may include every ring.
#pragma once
#include "Learning/Thing.h"
#include "Rendering/Thing.h"
