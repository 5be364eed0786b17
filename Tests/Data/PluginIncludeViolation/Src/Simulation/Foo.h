// Test data for Make/checkIncludes.cmake: a tools-ring header that BadModule.h includes.
#pragma once
