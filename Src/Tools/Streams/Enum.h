/**
 * @file Tools/Streams/Enum.h
 *
 * ENUM declares an enum whose element names are known at runtime:
 * @code
 * ENUM(Fruit,
 * {,
 *   apple,
 *   banana,
 * });
 * @endcode
 * yields `enum Fruit : unsigned char {apple, banana, numOfFruits}`, `Fruit_Info::numOfElements` and
 * the names through TypeRegistry. FOREACH_ENUM iterates over the elements.
 */

#pragma once

#include "Tools/Streams/MacroUtils.h"
#include "Tools/Streams/TypeRegistry.h"

#define MCSDA_PP_ENUM_DECL(c, e) e,
#define MCSDA_PP_ENUM_NAME(c, e) #e,

#define ENUM(Name, header, ...) \
  enum Name : unsigned char \
  { \
    MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENUM_DECL, ~, __VA_ARGS__) \
      numOf##Name##s \
  }; \
  struct Name##_Info \
  { \
    static constexpr unsigned numOfElements = static_cast<unsigned>(numOf##Name##s); \
  }; \
  inline static const bool mcsdaEnumRegistered_##Name = \
    TypeRegistry::addEnum<Name>({MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENUM_NAME, ~, __VA_ARGS__)})

/** FOREACH_ENUM(Type, var[, limit]) loops over all elements of an ENUM (or those below limit). */
#define FOREACH_ENUM(...) MCSDA_PP_L1_CAT(MCSDA_PP_FOREACH_ENUM_, MCSDA_PP_COUNT(__VA_ARGS__))(__VA_ARGS__)
#define MCSDA_PP_FOREACH_ENUM_2(Type, var) MCSDA_PP_FOREACH_ENUM_3(Type, var, Type##_Info::numOfElements)
#define MCSDA_PP_FOREACH_ENUM_3(Type, var, limit) \
  for(Type var = static_cast<Type>(0); static_cast<unsigned>(var) < static_cast<unsigned>(limit); \
      var = static_cast<Type>(static_cast<unsigned>(var) + 1))
