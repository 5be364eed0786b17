// Test data for Make/checkIncludes.cmake: Learning includes Rendering (line 4).
#pragma once
#include "Thing.h"
#include "Rendering/Thing.h"
