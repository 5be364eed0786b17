/**
 * @file Representations/MotionControl/OdometryData.h
 *
 * The robot's motion as the walk measured it, accumulated since the start: a pose in a frame of
 * its own (not the field's). Differences of two odometry poses are the robot's movement between
 * them, free of the jumps of the localisation.
 */

#pragma once

#include "Tools/Math/Pose2f.h"
#include "Tools/Streams/AutoStreamable.h"

STREAMABLE_WITH_BASE(OdometryData, Pose2f,
{,
});
