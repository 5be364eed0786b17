/**
 * @file BaselinePositionForKickOffCard.cpp
 *
 * This file implements the ready state of the baseline teams: every robot walks to the kick-off
 * pose of its player number (WalkToKickoffPose), taken from the table for the own or the
 * opponent's kick-off. The tables in the .cfg keep the poses legal: in the own half, outside the
 * centre circle when the opponent kicks off, one attacker next to the centre spot otherwise.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Communication/TeamInfo.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Module/ParameterRulesRegistry.h"
#include <algorithm>
#include <string>
#include <vector>

CARD(BaselinePositionForKickOffCard,
{,
  CALLS(Activity),
  CALLS(WalkToKickoffPose),
  REQUIRES(GameInfo),
  REQUIRES(OwnTeamInfo),
  REQUIRES(RobotInfo),
  LOADS_PARAMETERS(
  {,
    (std::vector<Pose2f>) ownKickoffPoses, /**< The pose of player i + 1 when the own team kicks off (field coordinates). */
    (std::vector<Pose2f>) opponentKickoffPoses, /**< The pose of player i + 1 when the opponent team kicks off. */
  }),
});

class BaselinePositionForKickOffCard : public BaselinePositionForKickOffCardBase
{
  bool preconditions() const override
  {
    return true;
  }

  bool postconditions() const override
  {
    return true;
  }

  void execute() override
  {
    theActivitySkill(BehaviorStatus::codeReleasePositionForKickOff);
    const bool ownKickoff = theGameInfo.kickingTeam == theOwnTeamInfo.teamNumber;
    theWalkToKickoffPoseSkill(kickoffPose(ownKickoff ? ownKickoffPoses : opponentKickoffPoses));
  }

  /** The pose of the robot's player number in a table (the last one for higher numbers). */
  Pose2f kickoffPose(const std::vector<Pose2f>& poses) const
  {
    if(poses.empty())
      return Pose2f(-1000.f, 0.f);
    const std::size_t index = static_cast<std::size_t>(std::max(theRobotInfo.number - 1, 0));
    return poses[std::min(index, poses.size() - 1)];
  }
};

MAKE_CARD(BaselinePositionForKickOffCard);

MAKE_PARAMETER_RULES(BaselinePositionForKickOffCard, BaselinePositionForKickOffCardCard::Parameters, parameters, rules)
{
  const auto checkRotations = [&rules](const std::string& attribute, const std::vector<Pose2f>& poses) {
    for(std::size_t i = 0; i < poses.size(); ++i)
      rules.within(attribute + "[" + std::to_string(i) + "].rotation", poses[i].rotation, -pi, pi);
  };
  checkRotations("ownKickoffPoses", parameters.ownKickoffPoses);
  checkRotations("opponentKickoffPoses", parameters.opponentKickoffPoses);
}
