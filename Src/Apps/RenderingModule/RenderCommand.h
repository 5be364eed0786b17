/**
 * @file Apps/RenderingModule/RenderCommand.h
 *
 * The options and the run of mcsda render (the command itself is registered by RenderingLibrary).
 */

#pragma once

#include "Apps/Commands/CommandLine.h"

namespace RenderCommand
{
  /** Declares the options of mcsda render on its app and returns what runs it. */
  CommandLine::Run declare(CLI::App& app);
}
