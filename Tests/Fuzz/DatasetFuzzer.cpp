/**
 * @file DatasetFuzzer.cpp
 *
 * libFuzzer target for the dataset file (DefenderDataset::decode): the input is the file's
 * bytes, decoded as they are and again with the CRC-32 at their end made to match. A
 * DatasetError is the expected answer to bad input; anything else that escapes, a crash, a
 * sanitizer report, a hang or a blow-up of memory is a finding. Built and run by Make/fuzz.
 */

#include "FuzzInput.h"
#include "Learning/Dataset/DefenderDataset.h"

namespace
{
  void decode(const std::string& bytes)
  {
    try
    {
      FuzzInput::report("dataset: " + std::to_string(DefenderDataset::decode(bytes, "fuzz.dat").size()) + " samples");
    }
    catch(const DatasetError& error)
    {
      FuzzInput::report(std::string("DatasetError: ") + error.what());
    }
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzInput::asItIsAndSealed(data, size, decode, FuzzInput::withFileCrc32);
  return 0;
}
