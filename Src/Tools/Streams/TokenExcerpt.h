/**
 * @file Tools/Streams/TokenExcerpt.h
 *
 * Offending tokens echoed in .cfg errors are cut to a readable length.
 */

#pragma once

#include <string>

/**
 * The token itself if it has at most 80 bytes, else its first 80 bytes (not splitting a UTF-8
 * character) followed by "… (N bytes)".
 */
std::string tokenExcerpt(const std::string& token);
