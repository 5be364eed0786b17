/**
 * @file Tools/BehaviorControl/Framework/FrameHooks.h
 *
 * Whether an object overrides a virtual frame hook of its base class (the preProcess() and
 * postProcess() that the card and skill registries call for every card and every skill
 * implementation in every frame), so that a registry calls a hook only where it does something:
 * with dozens of objects per robot, calls of empty defaults are a measurable part of a frame.
 * GCC's bound member function extension gives the function that a virtual call would reach;
 * with another compiler every hook counts as overridden (and is called, as before).
 */

#pragma once

namespace FrameHooks
{
  /**
   * @param object The object whose hook is looked at.
   * @param plain An object of a class that inherits the base's default hook.
   * @param hook The hook, e.g. &CardBase::preProcess.
   * @return Whether a call of the hook on object reaches another function than on plain.
   */
  template<typename Base> bool overridden(Base& object, Base& plain, void (Base::*hook)())
  {
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpmf-conversions"
    using Function = void (*)(Base*);
    return reinterpret_cast<Function>(object.*hook) != reinterpret_cast<Function>(plain.*hook);
#pragma GCC diagnostic pop
#else
    static_cast<void>(object);
    static_cast<void>(plain);
    static_cast<void>(hook);
    return true;
#endif
  }
}
