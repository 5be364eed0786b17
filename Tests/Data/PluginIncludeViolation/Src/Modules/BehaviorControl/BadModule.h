/**
 * @file BadModule.h
 * Test data for the plugin include check (Make/checkIncludes.cmake): a would-be
 * plugin header that breaks the dependency rule twice. It is never compiled; checking
 * it with SOURCE_DIR=Tests/Data/PluginIncludeViolation must fail.
 */

#pragma once

#include <opencv2/core.hpp>
#include "Simulation/Foo.h"
