// Test data for Make/checkIncludes.cmake: Rendering includes Learning (line 3) and Apps (line 4).
#pragma once
#include "Learning/Thing.h"
#include "Apps/Thing.h"
