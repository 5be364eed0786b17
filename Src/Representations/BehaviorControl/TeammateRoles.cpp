/**
 * @file TeammateRoles.cpp
 *
 * This file implements the access to the role assignment of a team.
 */

#include "TeammateRoles.h"

int TeammateRoles::operator[](const std::size_t i) const
{
  return i < roles.size() ? roles[i] : -1;
}

int& TeammateRoles::operator[](const std::size_t i)
{
  if(roles.size() <= i)
    roles.resize(i + 1, -1);
  return roles[i];
}
