/**
 * @file Simulation/Scene/SceneUnits.cpp
 */

#include "SceneUnits.h"
#include <charconv>
#include <cmath>
#include <vector>

namespace
{
  struct Suffix
  {
    const char* text;
    float scale;
  };

  const std::vector<Suffix>& suffixTable(SceneUnits::Quantity quantity)
  {
    using Q = SceneUnits::Quantity;
    static const std::vector<Suffix> none = {{"", 1.f}};
    static const std::vector<Suffix> length = {{"", 1.f}, {"mm", 0.001f}, {"cm", 0.01f}, {"dm", 0.1f}, {"m", 1.f}, {"km", 1000.f}};
    static const std::vector<Suffix> angle = {{"", 1.f}, {"degree", 3.14159265358979323846f / 180.f}, {"radian", 1.f}};
    static const std::vector<Suffix> angularVelocity = {{"", 1.f}, {"degree/s", 3.14159265358979323846f / 180.f}, {"radian/s", 1.f}};
    static const std::vector<Suffix> velocity = {{"", 1.f}, {"mm/s", 0.001f}, {"cm/s", 0.01f}, {"dm/s", 0.1f}, {"m/s", 1.f}, {"km/s", 1000.f}, {"km/h", 1.f / 3.6f}};
    static const std::vector<Suffix> acceleration = {{"", 1.f}, {"mm/s^2", 0.001f}, {"m/s^2", 1.f}};
    static const std::vector<Suffix> force = {{"", 1.f}, {"N", 1.f}};
    static const std::vector<Suffix> mass = {{"", 1.f}, {"g", 0.001f}, {"kg", 1.f}};
    static const std::vector<Suffix> inertia = {{"", 1.f}, {"g*mm^2", 1e-9f}, {"kg*m^2", 1.f}};
    static const std::vector<Suffix> time = {{"", 1.f}, {"s", 1.f}};
    switch(quantity)
    {
      case Q::length:
        return length;
      case Q::angle:
        return angle;
      case Q::angularVelocity:
        return angularVelocity;
      case Q::velocity:
        return velocity;
      case Q::acceleration:
        return acceleration;
      case Q::force:
        return force;
      case Q::mass:
        return mass;
      case Q::inertia:
        return inertia;
      case Q::time:
        return time;
      default:
        return none;
    }
  }

  bool isSpace(char c)
  {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
  }

  std::string_view trim(std::string_view text)
  {
    while(!text.empty() && isSpace(text.front()))
      text.remove_prefix(1);
    while(!text.empty() && isSpace(text.back()))
      text.remove_suffix(1);
    return text;
  }

  /** Reads a number from the front of text and removes it; a leading '+' is accepted. */
  std::optional<float> takeNumber(std::string_view& text)
  {
    const bool plus = !text.empty() && text.front() == '+';
    const char* begin = text.data() + (plus ? 1 : 0);
    float value = 0.f;
    const auto [end, error] = std::from_chars(begin, text.data() + text.size(), value);
    if(error != std::errc() || end == begin || !std::isfinite(value))
      return std::nullopt;
    text.remove_prefix(static_cast<std::size_t>(end - text.data()));
    return value;
  }

  std::optional<int> hexDigit(char c)
  {
    if(c >= '0' && c <= '9')
      return c - '0';
    if(c >= 'a' && c <= 'f')
      return c - 'a' + 10;
    if(c >= 'A' && c <= 'F')
      return c - 'A' + 10;
    return std::nullopt;
  }

  /** One channel of rgb(): an integer 0–255 or a percentage 0–100%. */
  std::optional<float> colorChannel(std::string_view text)
  {
    text = trim(text);
    std::optional<float> value = takeNumber(text);
    if(!value)
      return std::nullopt;
    text = trim(text);
    if(text == "%")
      return *value >= 0.f && *value <= 100.f ? std::optional<float>(*value / 100.f) : std::nullopt;
    if(text.empty() && *value >= 0.f && *value <= 255.f)
      return *value / 255.f;
    return std::nullopt;
  }
}

const char* SceneUnits::name(Quantity quantity)
{
  switch(quantity)
  {
    case Quantity::length:
      return "length";
    case Quantity::angle:
      return "angle";
    case Quantity::angularVelocity:
      return "angular velocity";
    case Quantity::velocity:
      return "velocity";
    case Quantity::acceleration:
      return "acceleration";
    case Quantity::force:
      return "force";
    case Quantity::mass:
      return "mass";
    case Quantity::inertia:
      return "inertia";
    case Quantity::time:
      return "time";
    default:
      return "number";
  }
}

std::string SceneUnits::suffixes(Quantity quantity)
{
  std::string result;
  for(const Suffix& suffix : suffixTable(quantity))
    if(*suffix.text)
      result += (result.empty() ? "" : ", ") + std::string(suffix.text);
  return result.empty() ? "none" : result;
}

std::optional<float> SceneUnits::parse(std::string_view text, Quantity quantity)
{
  text = trim(text);
  std::optional<float> value = takeNumber(text);
  if(!value)
    return std::nullopt;
  text = trim(text);
  for(const Suffix& suffix : suffixTable(quantity))
    if(text == suffix.text)
    {
      const float result = *value * suffix.scale;
      if((quantity == Quantity::mass || quantity == Quantity::time) && !(result > 0.f))
        return std::nullopt;
      return result;
    }
  return std::nullopt;
}

std::optional<bool> SceneUnits::parseBool(std::string_view text)
{
  text = trim(text);
  if(text == "true" || text == "1" || text == "on")
    return true;
  if(text == "false" || text == "0" || text == "off")
    return false;
  return std::nullopt;
}

std::optional<SceneColor> SceneUnits::parseColor(std::string_view text)
{
  text = trim(text);
  if(!text.empty() && text.front() == '#')
  {
    text.remove_prefix(1);
    std::vector<int> digits;
    for(const char c : text)
    {
      const std::optional<int> digit = hexDigit(c);
      if(!digit)
        return std::nullopt;
      digits.push_back(*digit);
    }
    std::vector<float> channels;
    if(digits.size() == 3 || digits.size() == 4)
      for(const int digit : digits)
        channels.push_back(static_cast<float>(digit * 17) / 255.f);
    else if(digits.size() == 6 || digits.size() == 8)
      for(std::size_t i = 0; i < digits.size(); i += 2)
        channels.push_back(static_cast<float>(digits[i] * 16 + digits[i + 1]) / 255.f);
    else
      return std::nullopt;
    return SceneColor{channels[0], channels[1], channels[2], channels.size() == 4 ? channels[3] : 1.f};
  }
  const bool withAlpha = text.substr(0, 5) == "rgba(";
  if(!withAlpha && text.substr(0, 4) != "rgb(")
    return std::nullopt;
  if(text.back() != ')')
    return std::nullopt;
  text = text.substr(withAlpha ? 5 : 4, text.size() - (withAlpha ? 6 : 5));
  std::vector<std::string_view> parts;
  for(std::size_t comma; (comma = text.find(',')) != std::string_view::npos;)
  {
    parts.push_back(text.substr(0, comma));
    text.remove_prefix(comma + 1);
  }
  parts.push_back(text);
  // B-Human's own scenes also write rgba(r,g,b) without alpha (opaque), so that is accepted too.
  if(parts.size() != 3u && !(withAlpha && parts.size() == 4u))
    return std::nullopt;
  SceneColor color;
  float* const channels[3] = {&color.r, &color.g, &color.b};
  for(int i = 0; i < 3; ++i)
  {
    const std::optional<float> channel = colorChannel(parts[i]);
    if(!channel)
      return std::nullopt;
    *channels[i] = *channel;
  }
  if(parts.size() == 4u)
  {
    std::string_view alphaText = trim(parts[3]);
    const std::optional<float> alpha = takeNumber(alphaText);
    if(!alpha || !trim(alphaText).empty() || *alpha < 0.f || *alpha > 1.f)
      return std::nullopt;
    color.a = *alpha;
  }
  return color;
}

std::optional<float> SceneUnits::lengthScale(std::string_view unit)
{
  unit = trim(unit);
  if(unit.empty())
    return std::nullopt;
  for(const Suffix& suffix : suffixTable(Quantity::length))
    if(*suffix.text && unit == suffix.text)
      return suffix.scale;
  return std::nullopt;
}
