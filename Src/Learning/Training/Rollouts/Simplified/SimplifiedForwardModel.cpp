/**
 * @file Learning/Training/Rollouts/Simplified/SimplifiedForwardModel.cpp
 */

#include "SimplifiedForwardModel.h"
#include "Learning/Training/DefenderReward.h"
#include <algorithm>
#include <cmath>

void checkRules(ParameterRules& rules, const SimplifiedModelParameters& parameters)
{
  rules.within("stepDuration", parameters.stepDuration, 1, 10000);
  rules.nonNegative("learnerSpeed", parameters.learnerSpeed);
  rules.nonNegative("learnerSpeedNoise", parameters.learnerSpeedNoise);
  rules.nonNegative("learnerDriftNoise", parameters.learnerDriftNoise);
  rules.nonNegative("interceptionDistance", parameters.interceptionDistance);
  rules.nonNegative("opponentSpeed", parameters.opponentSpeed);
  rules.nonNegative("opponentReach", parameters.opponentReach);
  rules.nonNegative("kickDistance", parameters.kickDistance);
  rules.within("kickProbability", parameters.kickProbability, 0., 1.);
  rules.nonNegative("kickSpeed", parameters.kickSpeed);
  rules.nonNegative("kickSpeedNoise", parameters.kickSpeedNoise);
  rules.nonNegative("kickDirectionNoise", parameters.kickDirectionNoise);
}

MCSDA_ROLLOUT_BACKEND(SimplifiedForwardModel, SimplifiedModelParameters, "simplified", "the learner and the ball in a simple model with noise; opponents near the ball kick it");

SimplifiedForwardModel::SimplifiedForwardModel(const RolloutSettings& settings, const SimplifiedModelParameters& parameters) : settings(settings), model(*settings.model), parameters(parameters), ownGoal(model.field.xPosOwnGroundLine, 0.f)
{}

SimplifiedForwardModel::State SimplifiedForwardModel::initialState(const RolloutStart& start) const
{
  const Pose2f worldToOwn = SimModel::teamToWorld(start.team).inverse();
  State state;
  state.learner = worldToOwn * start.world.robots[start.learner].pose.translation;
  state.ball = worldToOwn * start.world.ball.position;
  state.ballVelocity = start.world.ball.velocity.rotated(worldToOwn.rotation);
  for(int i = 0; i < start.world.robotCount; ++i)
    if(model.robots[i].team != start.team && start.world.robots[i].phase != SimRobotState::offField)
      state.opponents.push_back(worldToOwn * start.world.robots[i].pose.translation);
  return state;
}

DefenderFeatures SimplifiedForwardModel::features(const State& state)
{
  DefenderFeatures result;
  result.robot = state.learner;
  result.ball = state.ball;
  result.ballVelocity = state.ballVelocity;
  return result;
}

void SimplifiedForwardModel::step(State& state, DefenderAction::Action action, SimRandom& random) const
{
  const SimplifiedModelParameters& p = parameters;
  const FieldDimensions& field = model.field;
  if(!DefenderMotion::isFeasible(action, state.learner, field, settings.motion))
    action = DefenderAction::stand;
  const Vector2f direction = DefenderAction::direction(action);
  const float period = static_cast<float>(settings.decisionPeriod) / 1000.f;
  // Both numbers are drawn for every action, so that rollouts of different actions on the same
  // random stream stay aligned (common random numbers).
  const float speedFactor = std::max(0.f, 1.f + random.normal(p.learnerSpeedNoise));
  const float drift = random.normal(p.learnerDriftNoise);
  const Vector2f walk = direction * (p.learnerSpeed * speedFactor) + Vector2f(-direction.y(), direction.x()) * (drift / period);

  const int subSteps = std::max(1, settings.decisionPeriod / std::max(1, p.stepDuration));
  const float dt = period / static_cast<float>(subSteps);
  const float kickChance = 1.f - std::pow(1.f - std::clamp(p.kickProbability, 0.f, 1.f), 1.f / static_cast<float>(subSteps));
  const float deceleration = model.ballDeceleration;
  for(int s = 0; s < subSteps; ++s)
  {
    state.learner += walk * dt;
    state.learner.x() = std::clamp(state.learner.x(), -field.xPosOpponentGroundLine - settings.motion.fieldMargin, field.xPosOpponentGroundLine + settings.motion.fieldMargin);
    state.learner.y() = std::clamp(state.learner.y(), -field.yPosLeftSideline - settings.motion.fieldMargin, field.yPosLeftSideline + settings.motion.fieldMargin);

    // The ball rolls (constant deceleration) unless the learner controls it.
    const float learnerDistance = (state.learner - state.ball).norm();
    if(learnerDistance <= p.interceptionDistance)
      state.ballVelocity = Vector2f::Zero();
    const float speed = state.ballVelocity.norm();
    if(speed > 0.f)
    {
      const float newSpeed = std::max(0.f, speed - deceleration * dt);
      state.ball += state.ballVelocity * ((speed + newSpeed) / (2.f * speed) * dt);
      state.ballVelocity *= newSpeed / speed;
    }
    if(std::abs(state.ball.x()) > field.xPosOpponentGroundLine || std::abs(state.ball.y()) > field.yPosLeftSideline)
    {
      state.ball.x() = std::clamp(state.ball.x(), -field.xPosOpponentGroundLine, field.xPosOpponentGroundLine);
      state.ball.y() = std::clamp(state.ball.y(), -field.yPosLeftSideline, field.yPosLeftSideline);
      state.ballVelocity = Vector2f::Zero();
    }

    // Opponents near the ball go for it and may kick it towards the learner's goal.
    for(Vector2f& opponent : state.opponents)
    {
      const Vector2f toBall = state.ball - opponent;
      const float distance = toBall.norm();
      if(distance > p.opponentReach)
        continue;
      if(distance > p.kickDistance / 2.f)
        opponent += toBall * (std::min(p.opponentSpeed * dt, distance - p.kickDistance / 2.f) / distance);
      if((state.ball - opponent).norm() <= p.kickDistance && random.chance(kickChance) && (state.learner - state.ball).norm() > (opponent - state.ball).norm())
      {
        const float angle = (ownGoal - state.ball).angle() + random.normal(p.kickDirectionNoise);
        const float kick = p.kickSpeed * std::max(0.f, 1.f + random.normal(p.kickSpeedNoise));
        state.ballVelocity = Vector2f(std::cos(angle), std::sin(angle)) * kick;
      }
    }
  }
}

float SimplifiedForwardModel::rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, State* end, RolloutTrace* trace) const
{
  const Pose2f ownToWorld = SimModel::teamToWorld(start.team);
  State state = initialState(start);
  state.ball += Vector2f(random.normal(settings.ballPositionNoise), random.normal(settings.ballPositionNoise));
  state.ballVelocity += Vector2f(random.normal(settings.ballVelocityNoise), random.normal(settings.ballVelocityNoise));
  const float diagonal = model.fieldDiagonal();
  float value = 0.f;
  if(trace)
    trace->add(ownToWorld * state.learner, ownToWorld * state.ball);
  for(int h = 0; h < settings.horizon; ++h)
  {
    step(state, h == 0 ? first : policy.decide(features(state), ownGoal), random);
    value += defenderReward(settings.reward, state.learner, state.ball, ownGoal, diagonal);
    if(trace)
      trace->add(ownToWorld * state.learner, ownToWorld * state.ball);
  }
  if(end)
    *end = state;
  if(trace)
    trace->value = value;
  return value;
}
