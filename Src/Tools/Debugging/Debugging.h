/**
 * @file Tools/Debugging/Debugging.h
 *
 * The debugging macros that behaviour code uses. In the host OUTPUT_TEXT, OUTPUT_WARNING and
 * OUTPUT_ERROR print to stderr; debug drawings, plots and modify requests compile to nothing.
 */

#pragma once

#include <iostream>

#define OUTPUT_TEXT(text) static_cast<void>(std::cerr << text << std::endl)
#define OUTPUT_WARNING(text) static_cast<void>(std::cerr << "Warning: " << text << std::endl)
#define OUTPUT_ERROR(text) static_cast<void>(std::cerr << "Error: " << text << std::endl)
#define DEBUG_RESPONSE(id) if(false)
#define DEBUG_RESPONSE_ONCE(id) if(false)
#define MODIFY(id, object) static_cast<void>(0)
#define MODIFY_ONCE(id, object) static_cast<void>(0)
#define PLOT(id, value) static_cast<void>(0)
#define DECLARE_PLOT(id) static_cast<void>(0)
#define DECLARE_DEBUG_DRAWING(id, type) static_cast<void>(0)
#define DECLARE_DEBUG_RESPONSE(id) static_cast<void>(0)
#define COMPLEX_DRAWING(id) if(false)
#define CIRCLE(id, ...) static_cast<void>(0)
#define LINE(id, ...) static_cast<void>(0)
#define ARROW(id, ...) static_cast<void>(0)
#define CROSS(id, ...) static_cast<void>(0)
#define DRAW_TEXT(id, ...) static_cast<void>(0)
#define RECTANGLE(id, ...) static_cast<void>(0)
#define POSE_2D_SAMPLE(id, ...) static_cast<void>(0)
