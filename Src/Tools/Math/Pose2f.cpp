/**
 * @file Tools/Math/Pose2f.cpp
 *
 * Streaming of Pose2f.
 */

#include "Tools/Math/Pose2f.h"
#include "Tools/Streams/InOut.h"

void Pose2f::serialize(In* in, Out* out)
{
  Streaming::streamIt(in, out, "rotation", rotation);
  Streaming::streamIt(in, out, "translation", translation);
}
