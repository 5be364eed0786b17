/**
 * @file Tools/Math/Constants.h
 *
 * Physical and angular constants. The angular ones are also available in the global namespace.
 */

#pragma once

namespace Constants
{
  constexpr float g = 9806.65f; /**< Standard gravity in mm/s^2. */
  constexpr float g_1000 = g / 1000.f; /**< Standard gravity in m/s^2. */

  constexpr float e = 2.71828182845904523536f; /**< Euler's number. */

  constexpr float pi = 3.14159265358979323846f; /**< Half a turn. */
  constexpr float pi2 = 2.f * pi; /**< A full turn. */
  constexpr float pi3_2 = 1.5f * pi; /**< Three quarters of a turn. */
  constexpr float pi_2 = pi / 2.f; /**< A quarter turn. */
  constexpr float pi_4 = pi / 4.f; /**< An eighth of a turn. */
  constexpr float pi_8 = pi / 8.f; /**< A sixteenth of a turn. */
  constexpr float pi3_4 = 0.75f * pi; /**< Three eighths of a turn. */

  constexpr float motionCycleTime = 0.012f; /**< Duration of one motion frame in s. */
}

using Constants::pi;
using Constants::pi2;
using Constants::pi3_2;
using Constants::pi_2;
using Constants::pi_4;
using Constants::pi_8;
using Constants::pi3_4;
