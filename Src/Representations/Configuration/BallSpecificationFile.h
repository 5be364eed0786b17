/**
 * @file Representations/Configuration/BallSpecificationFile.h
 *
 * The one reader of ballSpecification.cfg (the host's ConfigurationDataProvider and the
 * simulator), with the ranges of its values. Not in B-Human.
 */

#pragma once

#include "Representations/Configuration/BallSpecification.h"

/** Reads ballSpecification.cfg from the configuration search path; throws ConfigError (file:line for bad values). */
void loadBallSpecification(BallSpecification& ballSpecification);
