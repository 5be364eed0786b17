/**
 * @file Tools/Streams/Streamable.h
 *
 * The base class of everything that can be read from and written to a stream: representations,
 * parameter structs, configuration files. STREAMABLE (AutoStreamable.h) generates serialize().
 */

#pragma once

class In;
class Out;

class Streamable
{
public:
  virtual ~Streamable() = default;

  /**
   * Reads all attributes from in (if in != nullptr) or writes them to out (otherwise).
   * Exactly one of the two pointers is set.
   */
  virtual void serialize(In* in, Out* out) = 0;
};

namespace Streaming
{
  /** Streams one named attribute; defined in Tools/Streams/InOut.h. */
  template<typename T> void streamIt(In* in, Out* out, const char* name, T& value);
}
