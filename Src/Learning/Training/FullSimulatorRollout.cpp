/**
 * @file Learning/Training/FullSimulatorRollout.cpp
 */

#include "FullSimulatorRollout.h"
#include "ActionFeasibility.h"
#include "DefenderReward.h"
#include "Simulation/Robots/MotionRequestTranslator.h"
#include "Simulation/World/SimWorld.h"
#include "Tools/Math/BHMath.h"
#include <algorithm>

FullSimulatorRollout::FullSimulatorRollout(const SimModel& model, const MCSDAParameters& parameters) : model(model), parameters(parameters) {}

DefenderFeatures FullSimulatorRollout::features(const WorldState& world, int learner, int team)
{
  const Pose2f worldToOwn = SimModel::teamToWorld(team).inverse();
  DefenderFeatures result;
  result.robot = worldToOwn * world.robots[learner].pose.translation;
  result.ball = worldToOwn * world.ball.position;
  result.ballVelocity = world.ball.velocity.rotated(worldToOwn.rotation);
  return result;
}

void FullSimulatorRollout::command(WorldState& world, int learner, int team, DefenderAction::Action action) const
{
  const Pose2f& pose = world.robots[learner].pose;
  const Pose2f ownToWorld = SimModel::teamToWorld(team);
  if(!isFeasible(action, ownToWorld.inverse() * pose.translation, model.field, parameters.feasibilityLookahead, parameters.fieldMargin))
    action = DefenderAction::stand;
  const Vector2f toBall = pose.inverse() * world.ball.position;
  const float ballAngle = toBall.squaredNorm() > 1.f ? toBall.angle() : 0.f;
  MotionRequest request;
  if(action == DefenderAction::stand && std::abs(ballAngle) < 10_deg)
    request.motion = MotionRequest::stand;
  else
  {
    const Vector2f direction = DefenderAction::direction(action).rotated(ownToWorld.rotation - pose.rotation);
    request.motion = MotionRequest::walkAtRelativeSpeed;
    request.walkSpeed = Pose2f(clip(parameters.turnGain * ballAngle, -1.f, 1.f), direction * parameters.walkSpeed);
  }
  world.robots[learner].command = MotionRequestTranslator::translate(model, request, pose);
}

float FullSimulatorRollout::rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, WorldState* end, RolloutTrace* trace) const
{
  WorldState world = start.world;
  world.random.reseed(random.next());
  // What the learner believes (and its policy decides on) is not the truth: the rollout starts
  // from a ball drawn around it, as in the simplified model.
  world.ball.position += Vector2f(random.normal(parameters.ballPositionNoise), random.normal(parameters.ballPositionNoise));
  world.ball.velocity += Vector2f(random.normal(parameters.ballVelocityNoise), random.normal(parameters.ballVelocityNoise));
  const float diagonal = model.fieldDiagonal();
  const unsigned frame = 1000u / static_cast<unsigned>(model.match.behaviorRate);
  float value = 0.f;
  if(trace)
    trace->add(world.robots[start.learner].pose.translation, world.ball.position);
  for(int h = 0; h < parameters.horizon; ++h)
  {
    const DefenderAction::Action action = h == 0 ? first : policy.decide(features(world, start.learner, start.team));
    const unsigned stepEnd = world.time + static_cast<unsigned>(parameters.decisionPeriod);
    unsigned nextCommand = world.time;
    while(world.time < stepEnd && !world.game.over)
    {
      if(world.time >= nextCommand)
      {
        // A behaviour frame: every robot's walk noise is drawn anew, as SimulatedRobot does.
        for(int i = 0; i < world.robotCount; ++i)
          world.robots[i].speedFactor = std::max(0.f, 1.f + world.random.normal(model.robot.walk.speedNoise));
        command(world, start.learner, start.team, action);
        nextCommand += frame;
      }
      SimWorld::step(model, world);
    }
    value += defenderReward(world.robots[start.learner].pose.translation, world.ball.position, diagonal);
    if(trace)
      trace->add(world.robots[start.learner].pose.translation, world.ball.position);
  }
  if(end)
    *end = world;
  if(trace)
    trace->value = value;
  return value;
}
