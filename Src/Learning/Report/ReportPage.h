/**
 * @file Learning/Report/ReportPage.h
 *
 * index.html of mcsda report, written from results.json's object (ReportResults.h) alone:
 * self-contained (inline CSS, no script, relative links only), with the tables, the figures
 * (PNG, linked to their SVG and CSV), the video, the evaluations against the two opponents and
 * what produced it (run.json). What was not run says "not run".
 */

#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace ReportPage
{
  std::string write(const nlohmann::json& results);

  /** Text with &, <, > and " escaped for HTML. */
  std::string escape(const std::string& text);
}
