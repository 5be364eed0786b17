/**
 * @file Tools/Streams/EnumIndexedArray.h
 *
 * ENUM_INDEXED_ARRAY(Elem, Enum): a std::array with one element per ENUM element, indexed by the
 * enum and streamed as a record whose attribute names are the element names.
 */

#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>

template<typename T, typename E, std::size_t N> struct EnumIndexedArray : public std::array<T, N>
{
  using Enum = E;

  EnumIndexedArray() = default;
  EnumIndexedArray(const std::array<T, N>& values) : std::array<T, N>(values) {}
  EnumIndexedArray(std::initializer_list<T> values)
  {
    std::size_t i = 0;
    for(const T& value : values)
      if(i < N)
        std::array<T, N>::operator[](i++) = value;
  }

  T& operator[](E e) { return std::array<T, N>::operator[](static_cast<std::size_t>(e)); }
  const T& operator[](E e) const { return std::array<T, N>::operator[](static_cast<std::size_t>(e)); }
  T& operator[](std::size_t i) { return std::array<T, N>::operator[](i); }
  const T& operator[](std::size_t i) const { return std::array<T, N>::operator[](i); }
};

#define ENUM_INDEXED_ARRAY(Elem, Enum) EnumIndexedArray<Elem, Enum, Enum##_Info::numOfElements>
