/**
 * @file Talk.cpp
 *
 * This file implements the skills that speak or play sounds, and the count-down at the end of a
 * half. Simulated robots in this host are silent: the skills remember what they would have said
 * or played (to act on changes only, as B-Human's do) but produce no output.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Communication/GameInfo.h"
#include <string>

SKILL_IMPLEMENTATION(TalkImpl,
{,
  CALLS(Say),
  IMPLEMENTS(CountDownHalfTime),
  IMPLEMENTS(PlaySound),
  IMPLEMENTS(Say),
  REQUIRES(GameInfo),
});

class TalkImpl : public TalkImplBase
{
  void execute(const CountDownHalfTime&) override
  {
    const int secondsRemaining = static_cast<int>(theGameInfo.secsRemaining);
    if(secondsRemaining >= 0 && secondsRemaining == lastCountDownStep - 1)
    {
      theSaySkill(std::to_string(secondsRemaining));
      lastCountDownStep = secondsRemaining;
    }
  }

  void execute(const PlaySound& p) override
  {
    lastSoundPlayed = p.name;
  }

  void execute(const Say& p) override
  {
    lastThingSaid = p.text;
  }

  void reset(const CountDownHalfTime&) override
  {
    lastCountDownStep = 11;
  }

  void reset(const PlaySound&) override
  {
    lastSoundPlayed.clear();
  }

  void reset(const Say&) override
  {
    lastThingSaid.clear();
  }

  std::string lastThingSaid; /**< The most recent text. */
  std::string lastSoundPlayed; /**< The most recent sound file. */
  int lastCountDownStep = 11; /**< The last second counted down. */
};

MAKE_SKILL_IMPLEMENTATION(TalkImpl);
