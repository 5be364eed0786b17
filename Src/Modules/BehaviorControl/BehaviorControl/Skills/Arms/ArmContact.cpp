/**
 * @file ArmContact.cpp
 *
 * This file implements the skills that take an arm back when it is touched. B-Human's version
 * does nothing on a simulated robot, and this host only has simulated robots (and no arm contact
 * model), so the arm requests keep their defaults.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"

SKILL_IMPLEMENTATION(ArmContactImpl,
{,
  IMPLEMENTS(ArmContact),
  IMPLEMENTS(ArmContactSingleArm),
});

class ArmContactImpl : public ArmContactImplBase
{
  void execute(const ArmContact&) override {}

  void execute(const ArmContactSingleArm&) override {}
};

MAKE_SKILL_IMPLEMENTATION(ArmContactImpl);
