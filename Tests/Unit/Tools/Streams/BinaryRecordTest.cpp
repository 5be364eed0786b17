/**
 * @file BinaryRecordTest.cpp
 *
 * Tests of the binary record codec (Tools/Streams/BinaryRecord.h, Crc32.h): the standard CRC-32,
 * little-endian values written and read back, reads past the end and leftover bytes reported with
 * their offsets, and the CRC-32 seal.
 */

#include "Tools/Streams/BinaryRecord.h"
#include "Tools/Streams/Crc32.h"
#include <gtest/gtest.h>
#include <limits>

TEST(Crc32Test, MatchesTheStandardCheckValue)
{
  EXPECT_EQ(Crc32::compute("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(Crc32::compute("", 0), 0u);
  EXPECT_EQ(Crc32::compute("The quick brown fox jumps over the lazy dog", 43), 0x414FA339u);
}

TEST(Crc32Test, EveryLengthAndAlignmentGivesTheBitwiseCrc)
{
  // The definition, one bit at a time, against the eight-bytes-at-a-time tables.
  const auto bitwise = [](const unsigned char* bytes, std::size_t size) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for(std::size_t i = 0; i < size; ++i)
    {
      crc ^= bytes[i];
      for(int bit = 0; bit < 8; ++bit)
        crc = crc & 1 ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
    }
    return crc ^ 0xFFFFFFFFu;
  };
  unsigned char data[80];
  for(std::size_t i = 0; i < sizeof(data); ++i)
    data[i] = static_cast<unsigned char>(i * 151 + 7);
  for(std::size_t start = 0; start < 8; ++start)
    for(std::size_t size = 0; start + size <= sizeof(data); ++size)
      ASSERT_EQ(Crc32::compute(data + start, size), bitwise(data + start, size)) << "from byte " << start << ", " << size << " bytes";
}

TEST(BinaryRecordTest, ValuesAreLittleEndianAndReadBack)
{
  std::string bytes;
  BinaryWriter out(bytes);
  out.u8(0x01);
  out.i8(-2);
  out.u16(0x0304);
  out.u32(0x05060708u);
  out.i32(-3);
  out.u64(0x090A0B0C0D0E0F10ull);
  out.f32(1.5f);
  out.bytes("xy");
  EXPECT_EQ(bytes, std::string("\x01\xFE\x04\x03\x08\x07\x06\x05\xFD\xFF\xFF\xFF\x10\x0F\x0E\x0D\x0C\x0B\x0A\x09\x00\x00\xC0\x3F"
                               "xy",
                     26));
  BinaryReader in(bytes.data(), bytes.size(), "the test record");
  EXPECT_EQ(in.u8(), 0x01u);
  EXPECT_EQ(in.i8(), -2);
  EXPECT_EQ(in.u16(), 0x0304u);
  EXPECT_EQ(in.u32(), 0x05060708u);
  EXPECT_EQ(in.i32(), -3);
  EXPECT_EQ(in.u64(), 0x090A0B0C0D0E0F10ull);
  EXPECT_EQ(in.f32(), 1.5f);
  EXPECT_EQ(in.bytes(2), "xy");
  EXPECT_EQ(in.position(), bytes.size());
  in.part = "the last field";
  EXPECT_NO_THROW(in.finish());
}

TEST(BinaryRecordTest, ReadsPastTheEndAndLeftoversNameTheByte)
{
  const std::string bytes("\x01\x02\x03\x04\x05\x06", 6);
  BinaryReader in(bytes.data(), bytes.size(), "the test record (6 bytes)");
  in.reading("the count").u32();
  try
  {
    in.reading("the seed").u32();
    ADD_FAILURE() << "read past the end";
  }
  catch(const BinaryReadError& error)
  {
    EXPECT_EQ(std::string(error.what()), "the test record (6 bytes) ends inside the seed");
    EXPECT_EQ(error.offset, 4u);
  }
  EXPECT_THROW(in.bytes(std::numeric_limits<std::size_t>::max()), BinaryReadError);
  in.part = "the count";
  try
  {
    in.finish();
    ADD_FAILURE() << "finished with bytes left";
  }
  catch(const BinaryReadError& error)
  {
    EXPECT_EQ(std::string(error.what()), "the test record (6 bytes) has 2 bytes after the count");
    EXPECT_EQ(error.offset, 4u);
  }
}

TEST(BinaryRecordTest, TheCrcSealsWhatWasWritten)
{
  std::string bytes = "header";
  BinaryWriter out(bytes);
  out.u32(42);
  out.crc32(6);
  ASSERT_EQ(bytes.size(), 6u + 4u + 4u);
  const std::uint32_t crc = Crc32::compute(bytes.data() + 6, 4);
  EXPECT_EQ(bytes.substr(10), std::string(reinterpret_cast<const char*>(&crc), 4)); // the test host is little-endian
  EXPECT_TRUE(endsWithCrc32(bytes.data() + 6, 8));
  EXPECT_FALSE(endsWithCrc32(bytes.data(), bytes.size()));
  bytes[7] ^= 1;
  EXPECT_FALSE(endsWithCrc32(bytes.data() + 6, 8));
  EXPECT_FALSE(endsWithCrc32(bytes.data(), 3));
}
