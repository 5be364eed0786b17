/**
 * @file Learning/Policy/PolicyFile.h
 *
 * DefenderPolicy files: the .cfg text that the plugin's DefenderPolicyProvider reads with the
 * framework's InMapFile, written with the framework's OutMap and a header comment.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderPolicy.h"
#include <string>

namespace PolicyFile
{
  /** The file's text: a comment naming what the policy was trained from and its size, then the .cfg. */
  std::string text(const DefenderPolicy& policy);

  /** Writes the file atomically (a temporary file renamed over the target). Throws std::runtime_error. */
  void write(const std::string& path, const DefenderPolicy& policy);

  /**
   * Reads a policy file (the name as given, not searched on the configuration path). Throws
   * ConfigError: "FILE:LINE: message" lines for malformed text, "FILE: invalid policy: ..." for a
   * policy that DefenderPolicy::check() rejects; UnreadableFileError for a missing file.
   */
  DefenderPolicy read(const std::string& path);
}
