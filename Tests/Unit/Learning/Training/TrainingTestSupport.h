/**
 * @file TrainingTestSupport.h
 *
 * What the training tests share: the shipped model and parameters, constant policies, synthetic
 * demonstrations and hand-made rollout starts.
 */

#pragma once

#include "Learning/Dataset/DefenderDataset.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Learning/Training/LearnerPolicy.h"
#include "Learning/Training/RolloutEvaluator.h"
#include "Learning/Training/RolloutStart.h"
#include "Platform/File.h"
#include "Learning/Training/Rollouts/FullSimulator/FullSimulatorRollout.h"
#include "Learning/Training/Rollouts/Simplified/SimplifiedForwardModel.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/SimWorld.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <gtest/gtest.h>
#include <functional>
#include <string>
#include <vector>

namespace TrainingTestSupport
{
  inline std::string configDirectory()
  {
    return std::string(MCSDA_SOURCE_DIR) + "/Config";
  }

  inline const SimModel& model()
  {
    static const SimModel shipped = SimModel::build(SceneLoader::load(configDirectory() + "/Scenes/Game5vs5.ros2"), configDirectory());
    return shipped;
  }

  /** Config/Learning/mcsda.cfg. */
  inline MCSDAParameters parameters()
  {
    MCSDAParameters result;
    EXPECT_TRUE(readMCSDAParameters(configDirectory(), configDirectory() + "/Learning/mcsda.cfg", result));
    return result;
  }

  /** What the shipped parameters give every rollout back-end. */
  inline RolloutSettings rolloutSettings(const MCSDAParameters& parameters = TrainingTestSupport::parameters())
  {
    return RolloutEvaluator::settings(model(), parameters);
  }

  /** A back-end's shipped parameters, Config/Learning/Rollouts/<name>.cfg. */
  template<typename Parameters> Parameters backendParameters(const std::string& name)
  {
    std::string text;
    const std::string file = RolloutBackends::parametersFile(configDirectory() + "/Learning/Rollouts", name);
    EXPECT_TRUE(File::readText(file, text)) << file;
    return RolloutBackends::readParameters<Parameters>(text, file);
  }

  /**
   * count demonstrations drawn with the seed: the learner somewhere in the own half (x -4000 to
   * -1000), the ball anywhere, labelled by the rule.
   */
  inline std::vector<DefenderSample> demonstrations(int count, std::uint64_t seed, const std::function<DefenderAction::Action(const DefenderFeatures&)>& rule)
  {
    std::vector<DefenderSample> samples;
    SimRandom random(seed);
    for(int i = 0; i < count; ++i)
    {
      DefenderSample sample;
      sample.features.robot = Vector2f(random.uniform(-4000.f, -1000.f), random.uniform(-2500.f, 2500.f));
      sample.features.ball = Vector2f(random.uniform(-4000.f, 4000.f), random.uniform(-2500.f, 2500.f));
      sample.action = rule(sample.features);
      samples.push_back(sample);
    }
    return samples;
  }

  /** A policy of one leaf. */
  inline DefenderPolicy constant(DefenderAction::Action action)
  {
    return singleActionPolicy(action, "");
  }

  /**
   * A PLAYING world with the first team's defender (the learner) at `learner` and the ball at
   * `ball` (world frame), every other robot far away at its start pose.
   */
  inline RolloutStart start(const Vector2f& learner, const Vector2f& ball, const Vector2f& ballVelocity = Vector2f::Zero(), int team = 0)
  {
    const SimModel& m = model();
    RolloutStart result;
    result.world = SimWorld::initialState(m, 7);
    result.world.game.state = STATE_PLAYING;
    result.learner = m.robotIndex(team, m.defenderNumber);
    result.team = team;
    for(int i = 0; i < result.world.robotCount; ++i)
      result.world.robots[i].pose = Pose2f(0.f, -4000.f + 900.f * static_cast<float>(i), 3100.f); // along a sideline
    result.world.robots[result.learner].pose = Pose2f(0.f, learner);
    result.world.ball.position = ball;
    result.world.ball.velocity = ballVelocity;
    return result;
  }
}
