/**
 * @file Apps/Commands/RenderingLibrary.cpp
 *
 * Loads the rendering module on demand, and registers mcsda render, whose options come from it.
 */

#include "RenderingLibrary.h"
#include <dlfcn.h>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace
{
  const char* const moduleName = "mcsda-rendering.so";

  const RenderingLibrary::Entries*& provided()
  {
    static const RenderingLibrary::Entries* entries = nullptr;
    return entries;
  }

  /** Beside the program, else where the build put it (for the test binaries, which live elsewhere). */
  std::string modulePath()
  {
    std::error_code error;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
    if(!error)
    {
      const std::filesystem::path beside = program.parent_path() / moduleName;
      if(std::filesystem::exists(beside, error))
        return beside.string();
    }
    return MCSDA_RENDERING_MODULE;
  }

  CommandLine::Run declareRender(CLI::App& app)
  {
    return RenderingLibrary::entries().declareRender(app);
  }
}

void RenderingLibrary::provide(const Entries& entries)
{
  provided() = &entries;
}

const RenderingLibrary::Entries& RenderingLibrary::entries()
{
  static std::mutex loading;
  const std::lock_guard<std::mutex> lock(loading);
  if(!provided())
  {
    const std::string path = modulePath();
    if(!dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL))
    {
      const char* why = dlerror();
      throw std::runtime_error("cannot load the rendering library " + path + ": " + (why ? why : "unknown error"));
    }
    if(!provided())
      throw std::runtime_error("the rendering library " + path + " provides no rendering");
  }
  return *provided();
}

bool RenderingLibrary::loaded()
{
  return provided() != nullptr;
}

MCSDA_COMMAND(render, "render", "render a match log into an H.264 MP4 replay (or a PNG frame) off-screen", declareRender);
