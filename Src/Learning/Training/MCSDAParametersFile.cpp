/**
 * @file Learning/Training/MCSDAParametersFile.cpp
 */

#include "MCSDAParametersFile.h"
#include "Tools/Streams/InStreams.h"

bool readMCSDAParameters(const std::string& file, MCSDAParameters& parameters)
{
  InMapFile stream(file);
  if(!stream.exists())
    return false;
  stream >> parameters;
  return true;
}
