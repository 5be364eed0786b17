// Test data for Make/checkPluginIncludes.cmake: a tools-ring header that BadModule.h includes.
#pragma once
