/**
 * @file Tools/Streams/InOut.h
 *
 * The abstract input and output streams and Streaming::streamIt, which maps every attribute type
 * (numbers, bools, strings, angles, ENUMs, Streamables, vectors, arrays, Eigen vectors and matrices)
 * onto the few structural and value operations that a concrete stream implements.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/EnumIndexedArray.h"
#include "Tools/Streams/Streamable.h"
#include "Tools/Streams/TypeRegistry.h"
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

/** An input stream: a tree of records, arrays and values, or a plain sequence of values. */
class In
{
public:
  virtual ~In() = default;

  /** The current value is a record. */
  virtual void beginRecord() = 0;
  /** Ends the current record (and may report attributes that were not read). */
  virtual void endRecord() = 0;
  /** Selects an attribute of the current record; false if it is missing (the value must then be skipped). */
  virtual bool beginField(const char* name) = 0;
  virtual void endField() = 0;
  /** The current value is an array; returns its number of elements. */
  virtual std::size_t beginArray() = 0;
  virtual void beginElement(std::size_t index) = 0;
  virtual void endElement() = 0;
  virtual void endArray() = 0;

  virtual void readBool(bool& value) = 0;
  /** Reads an integer and checks that it lies in [min, max]. */
  virtual void readInteger(long long& value, long long min, long long max) = 0;
  virtual void readUnsigned(unsigned long long& value, unsigned long long max) = 0;
  virtual void readFloat(double& value) = 0;
  /** Reads an angle in radians; text streams also accept the suffixes deg, rad and pi. */
  virtual void readAngle(float& value) = 0;
  virtual void readString(std::string& value) = 0;
  /** Reads an enum value; text streams accept the element names. */
  virtual void readEnum(int& value, const EnumDescriptor& descriptor) = 0;
  /** Reports a problem with the value just read (e.g. an array of the wrong size). */
  virtual void reportError(const std::string& message) = 0;
};

/** An output stream, the mirror image of In. */
class Out
{
public:
  virtual ~Out() = default;

  virtual void beginRecord() = 0;
  virtual void endRecord() = 0;
  virtual void beginField(const char* name) = 0;
  virtual void endField() = 0;
  virtual void beginArray(std::size_t size) = 0;
  virtual void beginElement(std::size_t index) = 0;
  virtual void endElement() = 0;
  virtual void endArray() = 0;

  virtual void writeBool(bool value) = 0;
  virtual void writeInteger(long long value) = 0;
  virtual void writeUnsigned(unsigned long long value) = 0;
  /** @param singlePrecision The value is a float (written with 9 instead of 17 significant digits). */
  virtual void writeFloat(double value, bool singlePrecision) = 0;
  virtual void writeAngle(float value) = 0;
  virtual void writeString(const std::string& value) = 0;
  virtual void writeEnum(int value, const EnumDescriptor& descriptor) = 0;
};

namespace Streaming
{
  // Exactly one of in and out is set. Every use of out is nevertheless guarded by "if(out)": GCC
  // specialises functions for out == nullptr and would otherwise warn about a null "this" in the
  // writing branches it cannot rule out (-Wnonnull at -O2/-O3).

  template<typename T> struct IsVector : std::false_type
  {};
  template<typename T, typename A> struct IsVector<std::vector<T, A>> : std::true_type
  {};
  template<typename T> struct IsStdArray : std::false_type
  {};
  template<typename T, std::size_t N> struct IsStdArray<std::array<T, N>> : std::true_type
  {};
  template<typename T> struct IsEnumIndexedArray : std::false_type
  {};
  template<typename T, typename E, std::size_t N> struct IsEnumIndexedArray<EnumIndexedArray<T, E, N>> : std::true_type
  {};
  template<typename T> struct IsEigenMatrix : std::false_type
  {};
  template<typename S, int R, int C, int O, int MR, int MC> struct IsEigenMatrix<Eigen::Matrix<S, R, C, O, MR, MC>> : std::true_type
  {};
  template<typename S, int R, int C, int O, int MR, int MC> struct IsEigenMatrix<Eigen::Array<S, R, C, O, MR, MC>> : std::true_type
  {};
  template<typename T> struct Dependent : std::false_type
  {};

  /** The descriptor of an ENUM type; reports an error through the stream if the enum is unknown. */
  template<typename E> const EnumDescriptor* enumDescriptor()
  {
    return TypeRegistry::getEnum(std::type_index(typeid(E)));
  }

  template<typename T> void streamValue(In* in, Out* out, T& value);

  template<typename T> void streamElements(In* in, Out* out, T* elements, std::size_t size)
  {
    for(std::size_t i = 0; i < size; ++i)
    {
      if(in)
      {
        in->beginElement(i);
        streamValue(in, out, elements[i]);
        in->endElement();
      }
      else if(out)
      {
        out->beginElement(i);
        streamValue(in, out, elements[i]);
        out->endElement();
      }
    }
  }

  template<typename M> void streamEigen(In* in, Out* out, M& m)
  {
    using Scalar = typename M::Scalar;
    static const char* const axes[] = {"x", "y", "z", "w"};
    if constexpr(M::ColsAtCompileTime == 1 && M::RowsAtCompileTime >= 1 && M::RowsAtCompileTime <= 4)
    {
      if(in)
        in->beginRecord();
      else if(out)
        out->beginRecord();
      for(int i = 0; i < M::RowsAtCompileTime; ++i)
      {
        Scalar& s = m(i);
        streamIt(in, out, axes[i], s);
      }
      if(in)
        in->endRecord();
      else if(out)
        out->endRecord();
    }
    else
    {
      static_assert(M::RowsAtCompileTime > 0 && M::ColsAtCompileTime > 0, "only fixed-size Eigen types can be streamed");
      // A matrix is a record with the array of its columns.
      using Column = Eigen::Matrix<Scalar, M::RowsAtCompileTime, 1>;
      std::array<Column, M::ColsAtCompileTime> columns;
      if(out)
        for(int c = 0; c < M::ColsAtCompileTime; ++c)
          columns[c] = m.col(c);
      if(in)
        in->beginRecord();
      else if(out)
        out->beginRecord();
      streamIt(in, out, "cols", columns);
      if(in)
      {
        in->endRecord();
        for(int c = 0; c < M::ColsAtCompileTime; ++c)
          m.col(c) = columns[c];
      }
      else if(out)
        out->endRecord();
    }
  }

  template<typename T> void streamValue(In* in, Out* out, T& value)
  {
    if constexpr(std::is_same_v<T, bool>)
    {
      if(in)
        in->readBool(value);
      else if(out)
        out->writeBool(value);
    }
    else if constexpr(std::is_enum_v<T>)
    {
      const EnumDescriptor* descriptor = enumDescriptor<T>();
      if(in)
      {
        int v = static_cast<int>(value);
        if(descriptor)
          in->readEnum(v, *descriptor);
        else
        {
          long long l = v;
          in->readInteger(l, 0, 255);
          v = static_cast<int>(l);
        }
        value = static_cast<T>(v);
      }
      else if(out && descriptor)
        out->writeEnum(static_cast<int>(value), *descriptor);
      else if(out)
        out->writeInteger(static_cast<long long>(value));
    }
    else if constexpr(std::is_integral_v<T> && std::is_signed_v<T>)
    {
      if(in)
      {
        long long v = value;
        in->readInteger(v, std::numeric_limits<T>::lowest(), std::numeric_limits<T>::max());
        value = static_cast<T>(v);
      }
      else if(out)
        out->writeInteger(value);
    }
    else if constexpr(std::is_integral_v<T>)
    {
      if(in)
      {
        unsigned long long v = value;
        in->readUnsigned(v, std::numeric_limits<T>::max());
        value = static_cast<T>(v);
      }
      else if(out)
        out->writeUnsigned(value);
    }
    else if constexpr(std::is_floating_point_v<T>)
    {
      if(in)
      {
        double v = value;
        in->readFloat(v);
        value = static_cast<T>(v);
      }
      else if(out)
        out->writeFloat(value, sizeof(T) == sizeof(float));
    }
    else if constexpr(std::is_same_v<T, Angle>)
    {
      if(in)
      {
        float v = value;
        in->readAngle(v);
        value = v;
      }
      else if(out)
        out->writeAngle(value);
    }
    else if constexpr(std::is_same_v<T, std::string>)
    {
      if(in)
        in->readString(value);
      else if(out)
        out->writeString(value);
    }
    else if constexpr(std::is_base_of_v<Streamable, T>)
    {
      if(in)
      {
        in->beginRecord();
        value.serialize(in, nullptr);
        in->endRecord();
      }
      else if(out)
      {
        out->beginRecord();
        value.serialize(nullptr, out);
        out->endRecord();
      }
    }
    else if constexpr(IsEnumIndexedArray<T>::value)
    {
      using E = typename T::Enum;
      const EnumDescriptor* descriptor = enumDescriptor<E>();
      if(in)
        in->beginRecord();
      else if(out)
        out->beginRecord();
      for(std::size_t i = 0; i < value.size(); ++i)
      {
        const std::string name = descriptor && i < descriptor->names.size() ? descriptor->names[i] : std::to_string(i);
        streamIt(in, out, name.c_str(), value[i]);
      }
      if(in)
        in->endRecord();
      else if(out)
        out->endRecord();
    }
    else if constexpr(IsVector<T>::value)
    {
      if(in)
      {
        const std::size_t size = in->beginArray();
        value.resize(size);
        if constexpr(std::is_same_v<typename T::value_type, bool>)
          for(std::size_t i = 0; i < size; ++i)
          {
            bool b = value[i];
            in->beginElement(i);
            in->readBool(b);
            in->endElement();
            value[i] = b;
          }
        else
          streamElements(in, out, value.data(), size);
        in->endArray();
      }
      else if(out)
      {
        out->beginArray(value.size());
        if constexpr(std::is_same_v<typename T::value_type, bool>)
          for(std::size_t i = 0; i < value.size(); ++i)
          {
            out->beginElement(i);
            out->writeBool(value[i]);
            out->endElement();
          }
        else
          streamElements(in, out, value.data(), value.size());
        out->endArray();
      }
    }
    else if constexpr(IsStdArray<T>::value)
    {
      if(in)
      {
        const std::size_t size = in->beginArray();
        if(size != value.size())
          in->reportError("expected an array of " + std::to_string(value.size()) + " elements, got " + std::to_string(size));
        streamElements(in, out, value.data(), std::min(size, value.size()));
        in->endArray();
      }
      else if(out)
      {
        out->beginArray(value.size());
        streamElements(in, out, value.data(), value.size());
        out->endArray();
      }
    }
    else if constexpr(IsEigenMatrix<T>::value)
      streamEigen(in, out, value);
    else
      static_assert(Dependent<T>::value, "this type cannot be streamed");
  }

  template<typename T> void streamIt(In* in, Out* out, const char* name, T& value)
  {
    if(in)
    {
      if(in->beginField(name))
        streamValue(in, out, value);
      in->endField();
    }
    else if(out)
    {
      out->beginField(name);
      streamValue(in, out, value);
      out->endField();
    }
  }

  /** Streams a value that is not const although the caller only has a const reference (writing). */
  template<typename T> void streamConst(Out& out, const T& value)
  {
    streamValue(nullptr, &out, const_cast<T&>(value));
  }

  template<typename T, typename = void> struct HasOnRead : std::false_type
  {};
  template<typename T> struct HasOnRead<T, std::void_t<decltype(std::declval<T&>().onRead())>> : std::true_type
  {};

  /** Calls value.onRead() if the type declares it (STREAMABLE's hook after reading). */
  template<typename T> void callOnRead(T& value)
  {
    if constexpr(HasOnRead<T>::value)
      value.onRead();
  }
}

/** Reads a whole value from a stream (a Streamable is read as the top-level record). */
template<typename T> In& operator>>(In& in, T& value)
{
  Streaming::streamValue(&in, nullptr, value);
  return in;
}

/** Writes a whole value to a stream. */
template<typename T> Out& operator<<(Out& out, const T& value)
{
  Streaming::streamConst(out, value);
  return out;
}
