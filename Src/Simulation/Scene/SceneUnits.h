/**
 * @file Simulation/Scene/SceneUnits.h
 *
 * The value syntaxes of SimRobot scene attributes: numbers with unit suffixes, booleans and
 * colours. Every function returns nothing for text it does not accept; the caller reports
 * where it came from.
 */

#pragma once

#include <optional>
#include <string>
#include <string_view>

/** An RGBA colour, every channel in [0, 1]. */
struct SceneColor
{
  float r = 0.f;
  float g = 0.f;
  float b = 0.f;
  float a = 1.f;

  bool operator==(const SceneColor& other) const { return r == other.r && g == other.g && b == other.b && a == other.a; }
};

namespace SceneUnits
{
  /** The physical quantities an attribute can have; each knows its suffixes and SI base unit. */
  enum class Quantity
  {
    number, /**< No unit at all. */
    length,
    angle,
    angularVelocity,
    velocity,
    acceleration,
    force,
    mass,
    inertia,
    time,
  };

  /** The quantity's name in messages, e.g. "length". */
  const char* name(Quantity quantity);

  /** The accepted suffixes, for messages, e.g. "mm, cm, dm, m, km". */
  std::string suffixes(Quantity quantity);

  /** A number, optional whitespace, and one of the quantity's exact suffixes (none = SI), in SI. */
  std::optional<float> parse(std::string_view text, Quantity quantity);

  /** true/1/on or false/0/off. */
  std::optional<bool> parseBool(std::string_view text);

  /** #rgb, #rgba, #rrggbb, #rrggbbaa, rgb(r,g,b) with 0–255 or percentages, rgba(r,g,b,a) with a in [0,1]. */
  std::optional<SceneColor> parseColor(std::string_view text);

  /** The scale of a Vertices unit (mm, cm, dm, m, km) to metres. */
  std::optional<float> lengthScale(std::string_view unit);
}
