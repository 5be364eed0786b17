/**
 * @file HeadMotionRequest.h
 *
 * This file declares a representation of the requested head motion.
 */

#pragma once

#include "Tools/Math/Angle.h"
#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"

STREAMABLE(HeadMotionRequest,
{
  ENUM(Mode,
  {,
    panTiltMode, /**< Move to pan and tilt at speed. */
    targetMode, /**< Look at target (relative to the hip center) at speed. */
    targetOnGroundMode, /**< Look at target on the ground at speed. */
    calibrationMode, /**< Move to pan and tilt without limiting them to the head limits. */
  });

  ENUM(CameraControlMode,
  {,
    autoCamera, /**< Choose the camera automatically. */
    lowerCamera, /**< Use the lower camera. */
    upperCamera, /**< Use the upper camera. */
  }),

  (Mode)(panTiltMode) mode, /**< How the head is moved. */
  (CameraControlMode)(lowerCamera) cameraControlMode, /**< Which camera looks at the target. */
  (Angle)(0) pan, /**< The pan angle (in rad). */
  (Angle)(0) tilt, /**< The tilt angle (in rad). */
  (Angle)(1) speed, /**< The maximum joint speed (in rad/s). */
  (Vector3f)(Vector3f::Zero()) target, /**< The point to look at (relative to the robot, in mm). */
  (bool)(false) stopAndGoMode, /**< Whether the head stops regularly while moving. */
});
