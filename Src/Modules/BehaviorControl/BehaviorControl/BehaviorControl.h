/**
 * @file Modules/BehaviorControl/BehaviorControl/BehaviorControl.h
 *
 * The behaviour module: it owns the robot's skills and cards and plays the root card
 * (behaviorControl.cfg) every frame. What the skills modify (motion, head and arm requests,
 * behaviour status) is what it provides. Its requirements are its own plus those of every card
 * and skill implementation linked into the program, as in B-Human.
 */

#pragma once

#include "Representations/BehaviorControl/ActivationGraph.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/MotionControl/ArmMotionRequest.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/Module/Module.h"
#include <memory>

STREAMABLE(SkillImplementationChoice,
{,
  (std::string) skill, /**< The skill interface. */
  (std::string) implementation, /**< The implementation chosen for it. */
});

/** The contents of BehaviorControl/skills.cfg. */
STREAMABLE(SkillsConfiguration,
{,
  (std::vector<SkillImplementationChoice>) skillImplementations,
});

MODULE(BehaviorControl,
{,
  REQUIRES(BallModel),
  REQUIRES(FrameInfo),
  REQUIRES(RobotInfo),
  PROVIDES(ActivationGraph),
  PROVIDES(ArmMotionRequest),
  PROVIDES(BehaviorStatus),
  PROVIDES(HeadMotionRequest),
  PROVIDES(MotionRequest),
  LOADS_PARAMETERS(
  {,
    (std::string) rootCard, /**< The card played every frame. */
  }),
});

class BehaviorControl : public BehaviorControlBase
{
public:
  BehaviorControl();
  /** A copy with copies of every skill and card (made while the copy's blackboard is current). */
  BehaviorControl(const BehaviorControl& other);
  ~BehaviorControl() override;

  /** The requirements of all cards and skills (the extra info of MAKE_MODULE). */
  static void addBehaviorInfo(std::vector<ModuleBase::Info>& info);

private:
  std::unique_ptr<SkillRegistry> skillRegistry;
  std::unique_ptr<CardRegistry> cardRegistry;
  CardBase* theRootCard = nullptr;
  std::vector<CardActivation> graphWritten; /**< What the activation graph's nodes were last written from (names by pointer). */
  ArmMotionRequest& theArmMotionRequest;
  MotionRequest& theMotionRequest;
  Skills::ActivitySkill* theActivitySkill = nullptr; /**< For penalised robots. */
  Skills::LookForwardSkill* theLookForwardSkill = nullptr;
  Skills::StandSkill* theStandSkill = nullptr;

  void beforeUpdates() override;
  void update(ActivationGraph& activationGraph) override;
  void update(ArmMotionRequest&) override {}
  void update(BehaviorStatus&) override {}
  void update(HeadMotionRequest&) override {}
  void update(MotionRequest&) override {}
};
