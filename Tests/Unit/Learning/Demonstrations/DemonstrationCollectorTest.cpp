/**
 * @file DemonstrationCollectorTest.cpp
 *
 * Tests of collecting demonstrations in a match: demonstrations are made and scored against
 * the ground truth, the same seed gives the same dataset, the misidentified demonstrations are
 * put down to the robot they followed, and the ground-truth labelling.
 */

#include "Learning/Demonstrations/DemonstrationCollector.h"
#include <gtest/gtest.h>

namespace
{
  std::vector<DefenderSample> collect(std::uint64_t seed, RecognitionScore& score)
  {
    MatchSetup setup;
    setup.configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config";
    setup.scene = setup.configDirectory + "/Scenes/Game5vs5.ros2";
    setup.scenarios = {"Default", "DirectAttack"};
    setup.seed = seed;
    Match match(setup);
    DemonstrationCollector collector(match, 0);
    while(match.step())
      collector.afterStep(match);
    score = collector.score();
    return collector.samples();
  }
}

TEST(DemonstrationCollectorTest, DemonstrationsAreMadeScoredAndDeterministic)
{
  RecognitionScore score, again;
  const std::vector<DefenderSample> samples = collect(1, score);
  ASSERT_GT(samples.size(), 0u);
  EXPECT_EQ(score.total(), static_cast<int>(samples.size()));
  for(const DefenderSample& sample : samples)
  {
    EXPECT_EQ(sample.source, DefenderSample::demonstration);
    EXPECT_LT(sample.features.robot.x(), 0.f) << "in the expert's own frame it defends its own half";
  }
  const std::vector<DefenderSample> repeated = collect(1, again);
  ASSERT_EQ(repeated.size(), samples.size());
  EXPECT_EQ(DefenderDataset::encode(repeated), DefenderDataset::encode(samples));
  EXPECT_EQ(again.correct(), score.correct());
  // Every demonstration of another robot is put down to the true robot nearest to its start.
  int attributed = 0;
  for(const int count : score.misidentifiedAs)
    attributed += count;
  EXPECT_EQ(attributed, score.misidentified);
  EXPECT_EQ(again.misidentifiedAs, score.misidentifiedAs);
}

TEST(DemonstrationCollectorTest, ScoresAddUpIncludingTheMisidentifiedBreakdown)
{
  RecognitionScore a, b;
  a.confusion[DefenderAction::stand][DefenderAction::stand] = 2;
  a.misidentified = 1;
  a.misidentifiedAs[3] = 1;
  b.confusion[DefenderAction::moveUp][DefenderAction::stand] = 1;
  b.misidentified = 2;
  b.misidentifiedAs[0] = 1;
  b.misidentifiedAs[3] = 1;
  a.add(b);
  EXPECT_EQ(a.total(), 3);
  EXPECT_EQ(a.correct(), 2);
  EXPECT_EQ(a.misidentified, 3);
  EXPECT_EQ(a.misidentifiedAs[0], 1);
  EXPECT_EQ(a.misidentifiedAs[3], 2);
}

TEST(DemonstrationCollectorTest, TruthClassifiesTheTrueMotionInTheExpertsFrame)
{
  const std::vector<DefenderAction::Action> identity = {DefenderAction::stand, DefenderAction::moveUp, DefenderAction::moveDown, DefenderAction::moveLeft, DefenderAction::moveRight};
  std::vector<unsigned> times;
  std::vector<Vector2f> towardsNegativeX;
  for(int i = 0; i < 16; ++i)
  {
    times.push_back(static_cast<unsigned>(1000 + 33 * i));
    towardsNegativeX.push_back(Vector2f(3000.f - 0.2f * 33.f * i, 0.f)); // 200 mm/s towards -x in the world
  }
  // The second team attacks towards -x: for it that is moveUp; for the first team moveDown.
  EXPECT_EQ(DemonstrationCollector::truth(times, towardsNegativeX, 1, 60.f, identity), DefenderAction::moveUp);
  EXPECT_EQ(DemonstrationCollector::truth(times, towardsNegativeX, 0, 60.f, identity), DefenderAction::moveDown);
  EXPECT_EQ(DemonstrationCollector::truth(times, towardsNegativeX, 1, 300.f, identity), DefenderAction::stand);
}
