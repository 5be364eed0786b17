/**
 * @file KickRequest.cpp
 *
 * This file implements the lookup of kicks by name.
 */

#include "KickRequest.h"
#include <cstring>

KickRequest::KickMotionID KickRequest::getKickMotionFromName(const char* name)
{
  FOREACH_ENUM(KickMotionID, kick)
  if(!std::strcmp(name, TypeRegistry::getEnumName(kick)))
    return kick;
  return numOfKickMotionIDs;
}
