/**
 * @file Learning/Training/Rollouts/FullSimulator/FullSimulatorRollout.cpp
 */

#include "FullSimulatorRollout.h"
#include "Learning/Training/DefenderReward.h"
#include "Simulation/Robots/MotionRequestTranslator.h"
#include "Simulation/World/SimWorld.h"
#include <algorithm>

void checkRules(ParameterRules&, const FullSimulatorParameters&) {} // only a bool: no ranges

MCSDA_ROLLOUT_BACKEND(FullSimulatorRollout, FullSimulatorParameters, "fullSimulator", "a copy of the match's world in the match simulator; the other robots keep their last commands");

FullSimulatorRollout::FullSimulatorRollout(const RolloutSettings& settings, const FullSimulatorParameters& parameters) : settings(settings), model(*settings.model), parameters(parameters) {}

DefenderFeatures FullSimulatorRollout::features(const WorldState& world, int learner, int team)
{
  const Pose2f worldToOwn = SimModel::teamToWorld(team).inverse();
  DefenderFeatures result;
  result.robot = worldToOwn * world.robots[learner].pose.translation;
  result.ball = worldToOwn * world.ball.position;
  result.ballVelocity = world.ball.velocity.rotated(worldToOwn.rotation);
  return result;
}

MotionRequest FullSimulatorRollout::request(const WorldState& world, int learner, int team, DefenderAction::Action action) const
{
  const Pose2f& pose = world.robots[learner].pose;
  const Pose2f ownToWorld = SimModel::teamToWorld(team);
  const Pose2f poseOnField(pose.rotation - ownToWorld.rotation, ownToWorld.inverse() * pose.translation);
  const DefenderWalk walk = DefenderMotion::walk(action, poseOnField, pose.inverse() * world.ball.position, model.field, settings.motion);
  MotionRequest request;
  request.motion = walk.stand ? MotionRequest::stand : MotionRequest::walkAtRelativeSpeed;
  if(!walk.stand)
    request.walkSpeed = walk.speed;
  return request;
}

float FullSimulatorRollout::rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, WorldState* end, RolloutTrace* trace) const
{
  WorldState world = start.world;
  world.random.reseed(random.next());
  // What the learner believes (and its policy decides on) is not the truth: the rollout starts
  // from a ball drawn around it, as in the simplified model.
  world.ball.position += Vector2f(random.normal(settings.ballPositionNoise), random.normal(settings.ballPositionNoise));
  world.ball.velocity += Vector2f(random.normal(settings.ballVelocityNoise), random.normal(settings.ballVelocityNoise));
  const float diagonal = model.fieldDiagonal();
  const Pose2f worldToOwn = SimModel::teamToWorld(start.team).inverse();
  const Vector2f ownGoal(model.field.xPosOwnGroundLine, 0.f);
  const unsigned frame = 1000u / static_cast<unsigned>(model.match.behaviorRate);
  float value = 0.f;
  if(trace)
    trace->add(world.robots[start.learner].pose.translation, world.ball.position);
  for(int h = 0; h < settings.horizon; ++h)
  {
    const DefenderAction::Action action = h == 0 ? first : policy.decide(features(world, start.learner, start.team), ownGoal);
    const unsigned stepEnd = world.time + static_cast<unsigned>(settings.decisionPeriod);
    unsigned nextCommand = world.time;
    while(world.time < stepEnd && !world.game.over)
    {
      if(world.time >= nextCommand)
      {
        // A behaviour frame: every robot's walk noise is drawn anew, as SimulatedRobot does.
        if(parameters.walkNoise)
          for(int i = 0; i < world.robotCount; ++i)
            world.robots[i].speedFactor = std::max(0.f, 1.f + world.random.normal(model.robot.walk.speedNoise));
        world.robots[start.learner].command = MotionRequestTranslator::translate(model, request(world, start.learner, start.team, action), world.robots[start.learner].pose);
        nextCommand += frame;
      }
      SimWorld::step(model, world);
    }
    value += defenderReward(settings.reward, worldToOwn * world.robots[start.learner].pose.translation, worldToOwn * world.ball.position, ownGoal, diagonal);
    if(trace)
      trace->add(world.robots[start.learner].pose.translation, world.ball.position);
  }
  if(end)
    *end = world;
  if(trace)
    trace->value = value;
  return value;
}
