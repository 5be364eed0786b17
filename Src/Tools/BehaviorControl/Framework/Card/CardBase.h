/**
 * @file Tools/BehaviorControl/Framework/Card/CardBase.h
 *
 * The interface of every card: preconditions, postconditions, execute, reset.
 */

#pragma once

class CardRegistryBase;

class CardBase
{
public:
  explicit CardBase(const char* name) : cardName(name) {}
  virtual ~CardBase() = default;
  CardBase& operator=(const CardBase&) = delete;

  /** Whether the card may be dealt. */
  virtual bool preconditions() const { return false; }
  /** Whether a card that is being played may be left. */
  virtual bool postconditions() const { return !preconditions(); }
  /** Plays the card for one frame. */
  virtual void execute() = 0;
  /** Called before execute() when the card was not played in the previous frame. */
  virtual void reset() {}

  /** Plays the card: reset() if it was not played in the previous frame, then execute(). */
  void call();

  const char* const cardName;

private:
  friend class CardRegistryBase;
  /** Called for every card at the start and end of every frame. */
  virtual void preProcess() {}
  virtual void postProcess() {}

  CardRegistryBase* registry = nullptr;
  unsigned lastFrame = 0; /**< The frame in which the card was played last (0: never). */

protected:
  /** Host extension (whole-match snapshots): a copy, which the copying registry then owns. */
  CardBase(const CardBase& other) : cardName(other.cardName), lastFrame(other.lastFrame) {}

  /** Names the current state of the card (for the activation graph). */
  void setCardState(const char* state);
  /** The time of the current frame (ms). */
  unsigned getCurrentFrameTime() const;
};
