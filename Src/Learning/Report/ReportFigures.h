/**
 * @file Learning/Report/ReportFigures.h
 *
 * The report's figures: gnuplot scripts, one per figure, from the templates CONFIG/Report/NAME.gp
 * (the one source of them), copied into DIR/figures/ (with @MOVING_AVERAGE_SECONDS@ and @TITLE_PREFIX@ replaced) and
 * run by gnuplot as a child process (posix_spawn, no shell). Each script reads its CSVs from ../data/ and
 * writes NAME.png (pngcairo) and NAME.svg; gnuplot runs in a fresh folder beside data/ and the
 * images are renamed into figures/ after it succeeded, so that none is ever seen half written.
 */

#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

struct ReportFigure
{
  const char* name; /**< The script's and the images' name. */
  const char* title; /**< For the page. */
  std::vector<const char*> tables; /**< The tables (ReportData.h) it plots; drawn only when all exist. */
  /**
   * The template, CONFIG/Report/SOURCE.gp; nullptr: NAME.gp. A figure of another template has
   * SOURCE replaced by NAME in it (its tables, its images). @TITLE_PREFIX@ in a template is
   * replaced by titlePrefix.
   */
  const char* source = nullptr;
  const char* titlePrefix = "";
};

namespace ReportFigures
{
  /** Every figure of the report, in the page's order. */
  const std::vector<ReportFigure>& all();

  /** gnuplot could not be run or failed: the message says which script and why. */
  class Error : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * Draws the figures whose tables exist into DIR/figures/ with the program `gnuplot` (a name
   * looked up on PATH, or a path) and removes the files of the others (from an earlier report); returns their names. The CSVs must be in DIR/data/ already.
   * Throws Error, or ReportInputError for a missing template.
   */
  std::vector<std::string> draw(const std::string& directory, const std::string& configDirectory, const nlohmann::json& tables, const std::string& gnuplot);
}
