/**
 * @file ReplayCorpus.cpp
 *
 * The main of a fuzz target in the normal build (no libFuzzer): runs LLVMFuzzerTestOneInput
 * once on every file given, or found below a folder given, in the order of their paths, so that
 * ctest keeps each target's corpus passing. Exits 1 if there is no input or one cannot be read;
 * a finding aborts or crashes as under libFuzzer.
 */

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
  std::vector<std::filesystem::path> inputs;
  for(int i = 1; i < argc; ++i)
    if(std::filesystem::is_directory(argv[i]))
    {
      for(const auto& entry : std::filesystem::recursive_directory_iterator(argv[i]))
        if(entry.is_regular_file())
          inputs.push_back(entry.path());
    }
    else
      inputs.emplace_back(argv[i]);
  std::sort(inputs.begin(), inputs.end());
  if(inputs.empty())
  {
    std::fprintf(stderr, "no inputs\n");
    return 1;
  }
  for(const std::filesystem::path& input : inputs)
  {
    std::ifstream stream(input, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    if(!stream.good() && !stream.eof())
    {
      std::fprintf(stderr, "%s: cannot read\n", input.c_str());
      return 1;
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%zu inputs replayed\n", inputs.size());
  return 0;
}
