// Test data for Make/checkIncludes.cmake: a Simulation header.
#pragma once
