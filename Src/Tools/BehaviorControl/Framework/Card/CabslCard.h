/**
 * @file Tools/BehaviorControl/Framework/Card/CabslCard.h
 *
 * Option-style cards: write option { ... } instead of execute():
 * @code
 * option
 * {
 *   theActivitySkill(BehaviorStatus::unknown);   // runs every frame
 *   common_transition { if(ballLost) goto search; }
 *   initial_state(start) { transition { if(state_time > 1000) goto walk; } action { theStandSkill(); } }
 *   state(walk) { transition { ... } action { ... } }
 *   state(search) { ... }
 * }
 * @endcode
 * A goto to another state enters it (state_time restarts) and runs its action in the same frame
 * without evaluating its transition; a goto to the current state only skips the transition.
 * reset() (called when the card was not played in the previous frame) returns to the initial
 * state and restarts option_time.
 * Like B-Human's, this header has no include guard and defines the macros option, transition,
 * action, common_transition, state_time, option_time, state( and initial_state(.
 */

#include <cstring>

#define option \
  const char* mcsdaCabslState = nullptr; \
  unsigned mcsdaCabslStateStart = 0; \
  unsigned mcsdaCabslOptionStart = 0; \
  bool mcsdaCabslJumped = false; \
  void reset() override \
  { \
    mcsdaCabslState = nullptr; \
    mcsdaCabslOptionStart = getCurrentFrameTime(); \
  } \
  void execute() override \
  { \
    mcsdaCabslJumped = false; \
    mcsdaCabslExecute(); \
  } \
  bool mcsdaCabslIsState(const char* name, bool initial) \
  { \
    if(!mcsdaCabslState && initial) \
    { \
      mcsdaCabslState = name; \
      mcsdaCabslStateStart = getCurrentFrameTime(); \
    } \
    if(mcsdaCabslState && std::strcmp(mcsdaCabslState, name) == 0) \
    { \
      setState(name); \
      return true; \
    } \
    return false; \
  } \
  void mcsdaCabslEnter(const char* name) \
  { \
    if(!mcsdaCabslState || std::strcmp(mcsdaCabslState, name) != 0) /* a goto to the current state keeps state_time (CABSL) */ \
    { \
      mcsdaCabslState = name; \
      mcsdaCabslStateStart = getCurrentFrameTime(); \
    } \
    mcsdaCabslJumped = true; \
  } \
  void mcsdaCabslExecute()

#define MCSDA_CABSL_STATE(name, initial) \
  if(false) \
  { \
    goto name; \
  name: \
    mcsdaCabslEnter(#name); \
  } \
  if(mcsdaCabslIsState(#name, initial))

#define initial_state(name) MCSDA_CABSL_STATE(name, true)
#define state(name) MCSDA_CABSL_STATE(name, false)
#define transition if(!mcsdaCabslJumped)
#define action
#define common_transition if(true)
#define state_time static_cast<int>(getCurrentFrameTime() - mcsdaCabslStateStart)
#define option_time static_cast<int>(getCurrentFrameTime() - mcsdaCabslOptionStart)
