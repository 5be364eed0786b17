/**
 * @file Simulation/World/SimPhysics.cpp
 */

#include "SimPhysics.h"
#include "SimMotion.h"
#include <algorithm>
#include <cmath>

namespace
{
  /** Bounces the ball off a contact with normal n (pointing to the ball) moving with surfaceVelocity. */
  bool bounce(Vector2f& velocity, const Vector2f& n, const Vector2f& surfaceVelocity, float restitution)
  {
    const float approachSpeed = (velocity - surfaceVelocity).dot(n);
    if(approachSpeed >= 0.f)
      return false;
    velocity -= (1.f + restitution) * approachSpeed * n;
    return true;
  }

  /** Keeps the ball out of a circle (centre, radius: obstacle + ball). Returns whether it touched. */
  bool collideCircle(Vector2f& position, Vector2f& velocity, const Vector2f& centre, float radius, const Vector2f& centreVelocity, float restitution, float heading)
  {
    const Vector2f offset = position - centre;
    const float distance = offset.norm();
    if(distance >= radius)
      return false;
    const Vector2f n = distance > 1e-3f ? Vector2f(offset / distance) : Vector2f(std::cos(heading), std::sin(heading));
    position = centre + n * radius;
    bounce(velocity, n, centreVelocity, restitution);
    return true;
  }

  /** Keeps the ball (radius r) off a segment a-b. */
  void collideSegment(Vector2f& position, Vector2f& velocity, const Vector2f& a, const Vector2f& b, float r, float restitution)
  {
    const Vector2f ab = b - a;
    const float t = std::clamp((position - a).dot(ab) / ab.squaredNorm(), 0.f, 1.f);
    const Vector2f closest = a + ab * t;
    const Vector2f offset = position - closest;
    const float distance = offset.norm();
    if(distance >= r || distance < 1e-4f)
      return;
    const Vector2f n = offset / distance;
    position = closest + n * r;
    bounce(velocity, n, Vector2f::Zero(), restitution);
  }

  bool onField(const SimRobotState& robot)
  {
    return robot.phase != SimRobotState::offField;
  }

  void collideRobots(const SimModel& model, WorldState& state, std::vector<SimEvent>* events)
  {
    const float minDistance = 2.f * model.robot.radius;
    for(int i = 0; i < state.robotCount; ++i)
      for(int j = i + 1; j < state.robotCount; ++j)
      {
        SimRobotState& a = state.robots[i];
        SimRobotState& b = state.robots[j];
        if(!onField(a) || !onField(b))
          continue;
        const Vector2f offset = b.pose.translation - a.pose.translation;
        const float distance = offset.norm();
        if(distance >= minDistance)
          continue;
        const Vector2f n = distance > 1e-3f ? Vector2f(offset / distance) : Vector2f(1.f, 0.f);
        const float push = (minDistance - distance) / 2.f;
        a.pose.translation -= n * push;
        b.pose.translation += n * push;
        const float closing = (a.velocity - b.velocity).dot(n);
        if(closing > model.robot.fallSpeed && state.random.chance(model.robot.fallProbability))
        {
          // The faster one keeps its feet.
          const int faller = a.velocity.squaredNorm() < b.velocity.squaredNorm() ? i : j;
          SimRobotState& robot = state.robots[faller];
          if(robot.phase != SimRobotState::fallen)
          {
            robot.phase = SimRobotState::fallen;
            robot.phaseEnd = state.time + static_cast<unsigned>(model.robot.getUpDuration);
            robot.kickContact = 0;
            robot.speed = Pose2f();
            if(events)
              events->push_back({SimEvent::fall, state.time, faller, model.robots[faller].team, 0, state.ball.position});
          }
        }
      }
  }

  void keepOnCarpet(const SimModel& model, SimRobotState& robot)
  {
    const float maxX = model.field.xPosOpponentFieldBorder - model.robot.radius;
    const float maxY = model.field.yPosLeftFieldBorder - model.robot.radius;
    robot.pose.translation.x() = std::clamp(robot.pose.translation.x(), -maxX, maxX);
    robot.pose.translation.y() = std::clamp(robot.pose.translation.y(), -maxY, maxY);
  }

  void moveBall(const SimModel& model, WorldState& state, float dt, std::vector<SimEvent>* events)
  {
    SimBallState& ball = state.ball;
    const float r = model.ballRadius;
    const float speed = ball.velocity.norm();
    const int subSteps = std::max(1, static_cast<int>(std::ceil(speed * dt / (r / 4.f))));
    const float h = dt / static_cast<float>(subSteps);
    const FieldDimensions& f = model.field;
    const float robotDistance = model.robot.radius + r;
    const float postDistance = f.goalPostRadius + r;
    for(int s = 0; s < subSteps; ++s)
    {
      SimPhysics::roll(model, ball.position, ball.velocity, h);
      for(int i = 0; i < state.robotCount; ++i)
      {
        const SimRobotState& robot = state.robots[i];
        if(!onField(robot))
          continue;
        if(collideCircle(ball.position, ball.velocity, robot.pose.translation, robotDistance, robot.velocity, model.robot.ballRestitution, robot.pose.rotation))
        {
          // A touch begins a contact episode: the robot was not in contact for 300 ms.
          if(events && (ball.lastContact[i] == 0 || state.time + 1 > ball.lastContact[i] + SimPhysics::contactGap))
            events->push_back({SimEvent::touch, state.time, i, model.robots[i].team, 0, ball.position});
          ball.lastContact[i] = state.time + 1;
          ball.lastTouch = i;
          ball.lastTouchTime = state.time;
        }
      }
      for(const Vector2f& post : model.goalPosts)
        collideCircle(ball.position, ball.velocity, post, postDistance, Vector2f::Zero(), SimPhysics::postRestitution, 0.f);
      // The nets: the back and both sides of each goal, from the posts to the back.
      for(const float side : {-1.f, 1.f})
      {
        const float xPost = side * f.xPosOpponentGoalPost;
        const float xBack = side * f.xPosOpponentGoal;
        const Vector2f backLeft(xBack, f.yPosLeftGoal), backRight(xBack, f.yPosRightGoal);
        collideSegment(ball.position, ball.velocity, backLeft, backRight, r, SimPhysics::netRestitution);
        collideSegment(ball.position, ball.velocity, Vector2f(xPost, f.yPosLeftGoal), backLeft, r, SimPhysics::netRestitution);
        collideSegment(ball.position, ball.velocity, Vector2f(xPost, f.yPosRightGoal), backRight, r, SimPhysics::netRestitution);
      }
    }
    // The carpet ends in a border: the ball stops there (the referee has called it out long before).
    const float maxX = f.xPosOpponentFieldBorder - r, maxY = f.yPosLeftFieldBorder - r;
    if(std::abs(ball.position.x()) > maxX || std::abs(ball.position.y()) > maxY)
    {
      ball.position.x() = std::clamp(ball.position.x(), -maxX, maxX);
      ball.position.y() = std::clamp(ball.position.y(), -maxY, maxY);
      ball.velocity = Vector2f::Zero();
    }
  }
}

void SimPhysics::roll(const SimModel& model, Vector2f& position, Vector2f& velocity, float dt)
{
  const float speed = velocity.norm();
  if(speed <= 0.f)
    return;
  const float stopTime = speed / model.ballDeceleration;
  const float t = std::min(dt, stopTime);
  const Vector2f direction = velocity / speed;
  position += direction * (speed * t - 0.5f * model.ballDeceleration * t * t);
  velocity = t < stopTime ? Vector2f(direction * (speed - model.ballDeceleration * t)) : Vector2f::Zero();
}

void SimPhysics::step(const SimModel& model, WorldState& state, float dt, std::vector<SimEvent>* events)
{
  for(int i = 0; i < state.robotCount; ++i)
    SimMotion::step(model, state, i, dt, events);
  collideRobots(model, state, events);
  for(int i = 0; i < state.robotCount; ++i)
    if(onField(state.robots[i]))
      keepOnCarpet(model, state.robots[i]);
  moveBall(model, state, dt, events);
}
