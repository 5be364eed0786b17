/**
 * @file Tools/Precompiled/BHumanPch.h
 *
 * Included before every source file (-include), as B-Human's precompiled header is, so that
 * plugin files see the same declarations here as in a B-Human tree.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Math/Angle.h"
#include "Tools/Math/BHMath.h"
#include "Tools/Math/Constants.h"
#include "Tools/Math/Geometry.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Math/Pose3f.h"
#include "Tools/Math/Transformation.h"
#include "Tools/Module/Module.h"
#include "Tools/Streams/AutoStreamable.h"
#include <algorithm>
#include <list>
#include <sstream>
