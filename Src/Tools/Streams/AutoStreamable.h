/**
 * @file Tools/Streams/AutoStreamable.h
 *
 * STREAMABLE declares a struct with streamed attributes:
 * @code
 * STREAMABLE(Name,
 * {
 *   ENUM(Mode, {, a, b, });          // header: declarations up to the first top-level comma
 *   Vector2f cache,                  // the last header declaration needs no ';'
 *   (Vector2f)(Vector2f::Zero()) pos, // (type)(init...) name
 *   (Mode)(a) mode,
 *   (int) count,                     // (type) name: default-initialised
 * });
 * STREAMABLE_WITH_BASE(Name, Base, { ..., ... });
 * @endcode
 * The generated serialize() streams the attributes in order and calls onRead() after reading if
 * the struct declares one. The field macros below are shared with MODULE, CARD and skills.
 */

#pragma once

#include "Tools/Streams/Enum.h"
#include "Tools/Streams/InOut.h"
#include "Tools/Streams/MacroUtils.h"
#include "Tools/Streams/Streamable.h"

#define COMMA ,

namespace Streaming
{
  /** Lets "(unsigned char)(7)" be written as a functional cast. */
  template<typename T> using TypeIdentity = T;
}

// An attribute entry e is "(T)(init...) name" or "(T) name".
#define MCSDA_PP_FAPPLY(m, args) m args
#define MCSDA_PP_FAPPLY2(m, args) m args
#define MCSDA_PP_FUNWRAP(...) __VA_ARGS__
#define MCSDA_PP_FEAT(...)
#define MCSDA_PP_FIF(c) MCSDA_PP_FIF_I(c)
#define MCSDA_PP_FIF_I(c) MCSDA_PP_FIF_##c
#define MCSDA_PP_FIF_0(t, f) f
#define MCSDA_PP_FIF_1(t, f) t
#define MCSDA_PP_FIELD_SPLIT(e) MCSDA_PP_FIELD_SPLIT_I e
#define MCSDA_PP_FIELD_SPLIT_I(...) (__VA_ARGS__),
#define MCSDA_PP_FIELD_INIT_SPLIT(...) (__VA_ARGS__),

/** The member declaration of an attribute: "T name;" or "T name = T(init...);". */
#define MCSDA_PP_FIELD_DECL(c, e) MCSDA_PP_FAPPLY(MCSDA_PP_FIELD_DECL_I, (MCSDA_PP_FIELD_SPLIT(e)))
#define MCSDA_PP_FIELD_DECL_I(type, rest) \
  MCSDA_PP_FIF(MCSDA_PP_IS_PAREN(rest)) \
  (MCSDA_PP_FIELD_DECL_INIT, MCSDA_PP_FIELD_DECL_PLAIN)(type, rest)
#define MCSDA_PP_FIELD_DECL_PLAIN(type, rest) MCSDA_PP_FUNWRAP type rest;
#define MCSDA_PP_FIELD_DECL_INIT(type, rest) \
  MCSDA_PP_FAPPLY2(MCSDA_PP_FIELD_DECL_INIT_I, (type, MCSDA_PP_FIELD_INIT_SPLIT rest))
#define MCSDA_PP_FIELD_DECL_INIT_I(type, init, name) MCSDA_PP_FUNWRAP type name = Streaming::TypeIdentity<MCSDA_PP_FUNWRAP type> init;

/** The name of an attribute. */
#define MCSDA_PP_FIELD_NAME(e) MCSDA_PP_FAPPLY(MCSDA_PP_FIELD_NAME_I, (MCSDA_PP_FIELD_SPLIT(e)))
#define MCSDA_PP_FIELD_NAME_I(type, rest) MCSDA_PP_FIF(MCSDA_PP_IS_PAREN(rest))(MCSDA_PP_FEAT rest, rest)

/** The statement that streams an attribute. */
#define MCSDA_PP_FIELD_STREAM(c, e) MCSDA_PP_FIELD_STREAM_I(MCSDA_PP_FIELD_NAME(e))
#define MCSDA_PP_FIELD_STREAM_I(name) MCSDA_PP_FIELD_STREAM_II(name)
#define MCSDA_PP_FIELD_STREAM_II(name) Streaming::streamIt(in, out, #name, name);

#define STREAMABLE(Name, header, ...) \
  struct Name : public Streamable header; \
  MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_FIELD_DECL, ~, __VA_ARGS__) \
public: \
  void serialize(In* in, Out* out) override \
  { \
    static_cast<void>(out); /* unused if there are no attributes */ \
    MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_FIELD_STREAM, ~, __VA_ARGS__) \
    if(in) \
      Streaming::callOnRead(*this); \
  } \
  }

#define STREAMABLE_WITH_BASE(Name, Base, header, ...) \
  struct Name : public Base header; \
  MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_FIELD_DECL, ~, __VA_ARGS__) \
public: \
  void serialize(In* in, Out* out) override \
  { \
    Base::serialize(in, out); \
    MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_FIELD_STREAM, ~, __VA_ARGS__) \
    if(in) \
      Streaming::callOnRead(*this); \
  } \
  }
