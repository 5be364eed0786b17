/**
 * @file Tools/Global.h
 *
 * The context of the robot whose code is running on this thread: its settings and the
 * configuration folder. A simulator runs many robots in one process, so the context is set per
 * thread with a Global::Scope around everything that constructs or executes one robot's modules.
 */

#pragma once

#include <string>

struct Settings;

class Global
{
public:
  /** Makes a robot's context current on this thread for the lifetime of the scope (nests). */
  class Scope
  {
  public:
    /** configDirectory must outlive the scope: it is referred to, not copied (a robot's frame allocates nothing here). */
    Scope(const Settings& settings, const std::string& configDirectory);
    /** A temporary name is kept by the scope. */
    Scope(const Settings& settings, std::string&& configDirectory);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    const Settings* previousSettings;
    const std::string* previousConfigDirectory;
    std::string kept; /**< The name given as a temporary */
  };

  /** The current robot's settings (defaults if no scope is active). */
  static const Settings& getSettings();

  /** The current configuration folder ("Config" if no scope is active). */
  static const std::string& getConfigDirectory();
};
