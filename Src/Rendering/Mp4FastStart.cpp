/**
 * @file Rendering/Mp4FastStart.cpp
 */

#include "Mp4FastStart.h"
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace
{
  struct Box
  {
    std::uint64_t offset; /**< Of its header in the file. */
    std::uint64_t size; /**< Header included. */
    std::uint32_t header; /**< 8, or 16 with a 64-bit size. */
    char type[5];
  };

  std::uint32_t read32(const unsigned char* p) { return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3]; }

  std::uint64_t read64(const unsigned char* p) { return (std::uint64_t(read32(p)) << 32) | read32(p + 4); }

  void write32(unsigned char* p, std::uint32_t v)
  {
    p[0] = static_cast<unsigned char>(v >> 24);
    p[1] = static_cast<unsigned char>(v >> 16);
    p[2] = static_cast<unsigned char>(v >> 8);
    p[3] = static_cast<unsigned char>(v);
  }

  void write64(unsigned char* p, std::uint64_t v)
  {
    write32(p, static_cast<std::uint32_t>(v >> 32));
    write32(p + 4, static_cast<std::uint32_t>(v));
  }

  /** The top-level boxes of a file, empty if it is not a sequence of well-formed boxes. */
  std::vector<Box> topLevelBoxes(std::ifstream& in, std::uint64_t fileSize)
  {
    std::vector<Box> boxes;
    for(std::uint64_t offset = 0; offset < fileSize;)
    {
      unsigned char header[16];
      if(fileSize - offset < 8 || !in.seekg(static_cast<std::streamoff>(offset)) || !in.read(reinterpret_cast<char*>(header), 8))
        return {};
      Box box{offset, read32(header), 8, {0}};
      std::memcpy(box.type, header + 4, 4);
      if(box.size == 1)
      {
        if(fileSize - offset < 16 || !in.read(reinterpret_cast<char*>(header + 8), 8))
          return {};
        box.size = read64(header + 8);
        box.header = 16;
      }
      else if(box.size == 0)
        box.size = fileSize - offset;
      if(box.size < box.header || box.size > fileSize - offset)
        return {};
      boxes.push_back(box);
      offset += box.size;
    }
    return boxes;
  }

  /** Adds delta to every chunk offset in the boxes of data[begin, end); false if it does not fit or a box is malformed. */
  bool shiftChunkOffsets(std::vector<unsigned char>& data, std::size_t begin, std::size_t end, std::uint64_t delta)
  {
    for(std::size_t offset = begin; offset + 8 <= end;)
    {
      const std::uint32_t size = read32(&data[offset]);
      const std::string type(reinterpret_cast<const char*>(&data[offset + 4]), 4);
      if(size < 8 || offset + size > end)
        return false;
      if(type == "trak" || type == "mdia" || type == "minf" || type == "stbl")
      {
        if(!shiftChunkOffsets(data, offset + 8, offset + size, delta))
          return false;
      }
      else if(type == "stco" || type == "co64")
      {
        if(size < 16)
          return false;
        const std::uint32_t count = read32(&data[offset + 12]);
        const std::size_t width = type == "stco" ? 4 : 8;
        if(16 + static_cast<std::uint64_t>(count) * width > size)
          return false;
        for(std::uint32_t i = 0; i < count; ++i)
        {
          unsigned char* entry = &data[offset + 16 + i * width];
          if(width == 4)
          {
            const std::uint64_t shifted = read32(entry) + delta;
            if(shifted > 0xffffffffull)
              return false;
            write32(entry, static_cast<std::uint32_t>(shifted));
          }
          else
            write64(entry, read64(entry) + delta);
        }
      }
      offset += size;
    }
    return true;
  }
}

bool Mp4FastStart::rewrite(const std::string& from, const std::string& to)
{
  std::ifstream in(from, std::ios::binary | std::ios::ate);
  if(!in)
    throw std::runtime_error(from + ": cannot read the video");
  const std::uint64_t fileSize = static_cast<std::uint64_t>(in.tellg());
  const std::vector<Box> boxes = topLevelBoxes(in, fileSize);
  std::size_t moov = boxes.size(), mdat = boxes.size();
  for(std::size_t i = 0; i < boxes.size(); ++i)
  {
    if(!std::strcmp(boxes[i].type, "moov") && moov == boxes.size())
      moov = i;
    if(!std::strcmp(boxes[i].type, "mdat") && mdat == boxes.size())
      mdat = i;
  }
  if(boxes.empty() || std::strcmp(boxes[0].type, "ftyp") || moov == boxes.size() || mdat == boxes.size() || moov < mdat || boxes[moov].header != 8)
    return false;
  std::vector<unsigned char> index(static_cast<std::size_t>(boxes[moov].size));
  in.seekg(static_cast<std::streamoff>(boxes[moov].offset));
  if(!in.read(reinterpret_cast<char*>(index.data()), static_cast<std::streamsize>(index.size())))
    throw std::runtime_error(from + ": cannot read the video");
  // Everything between ftyp and moov moves back by the index's size.
  if(!shiftChunkOffsets(index, 8, index.size(), boxes[moov].size))
    return false;
  std::ofstream out(to, std::ios::binary | std::ios::trunc);
  if(!out)
    throw std::runtime_error(to + ": cannot write the video");
  const auto copy = [&](const Box& box) {
    std::vector<char> buffer(1 << 20);
    in.seekg(static_cast<std::streamoff>(box.offset));
    for(std::uint64_t left = box.size; left > 0;)
    {
      const std::size_t chunk = static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer.size()));
      if(!in.read(buffer.data(), static_cast<std::streamsize>(chunk)) || !out.write(buffer.data(), static_cast<std::streamsize>(chunk)))
        throw std::runtime_error(to + ": cannot write the video");
      left -= chunk;
    }
  };
  copy(boxes[0]);
  out.write(reinterpret_cast<const char*>(index.data()), static_cast<std::streamsize>(index.size()));
  for(std::size_t i = 1; i < boxes.size(); ++i)
    if(i != moov)
      copy(boxes[i]);
  out.flush();
  if(!out)
    throw std::runtime_error(to + ": cannot write the video");
  return true;
}
