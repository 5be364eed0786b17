/**
 * @file Learning/Training/MCSDAParametersFile.h
 *
 * Reads the MCSDA parameters (Config/Learning/mcsda.cfg) with the framework's strict .cfg reading:
 * unknown or missing attributes are ConfigErrors naming file and line.
 */

#pragma once

#include "MCSDAParameters.h"
#include <string>

/** False if the file cannot be read; throws ConfigError for bad content. */
bool readMCSDAParameters(const std::string& file, MCSDAParameters& parameters);
