/**
 * @file MotionPhase.h
 *
 * This file declares the base of the phases the motion executes one after another (standing,
 * a walk step, a kick, ...) and the enumeration of their types.
 */

#pragma once

#include "Tools/Math/Pose2f.h"
#include "Tools/Streams/Enum.h"
#include <memory>

struct MotionRequest;

struct MotionPhase
{
  ENUM(Type,
  {,
    playDead,
    stand,
    walk,
    kick,
    fall,
    getUp,
    keyframeMotion,
    replayWalk,
  });

  ENUM(Limb,
  {,
    head,
    leftArm,
    rightArm,
  });

  /**
   * A phase of a type.
   * @param type The type.
   */
  explicit MotionPhase(Type type) : type(type)
  {}

  virtual ~MotionPhase() = default;

  /** Updates the state of the phase (once per frame). */
  virtual void update() {}

  /**
   * Whether the phase should end.
   * @param motionRequest The current request.
   */
  virtual bool isDone(const MotionRequest& motionRequest) const = 0;

  /**
   * The phase that must follow this one.
   * @param defaultNextPhase The phase that would follow otherwise.
   * @return The phase, or nullptr to use the default.
   */
  virtual std::unique_ptr<MotionPhase> createNextPhase(const MotionPhase& defaultNextPhase) const
  {
    static_cast<void>(defaultNextPhase);
    return std::unique_ptr<MotionPhase>();
  }

  /**
   * The limbs (a bit set of Limb) that this phase leaves to others.
   * @return 0: the phase controls all limbs.
   */
  virtual unsigned freeLimbs() const
  {
    return 0;
  }

  Type type; /**< The type of the phase. */
  unsigned kickType = 0; /**< The kick of a kick phase (a KickInfo::KickType; unsigned because of the include order). */
};
