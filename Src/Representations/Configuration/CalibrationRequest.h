/**
 * @file CalibrationRequest.h
 *
 * This file declares a representation of a request to calibrate parts of the robot. The host has
 * no camera calibration, so only the requests that do not depend on it are represented.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(CalibrationRequest,
{,
  (unsigned)(0) totalNumOfSamples, /**< The number of samples the camera calibration records. */
  (unsigned)(0) serialNumberIMUCalibration, /**< Incremented with every request to calibrate the IMU. */
  (unsigned)(0) serialNumberFootSoleRotationCalibration, /**< Incremented with every request to calibrate the foot sole rotation. */
  (bool)(false) preciseJointPositions, /**< Whether the legs reach the exact joint positions instead of saving energy. */
});
