// Test data for Make/checkIncludes.cmake: a host header that includes Rendering in <> (line 3).
#pragma once
#include <Rendering/Thing.h>
