/**
 * @file Learning/Report/ReportCsv.h
 *
 * A report table (ReportData.h) as CSV: the header row of its columns, then one line per row;
 * a number as JSON writes it (the shortest text that reads back to the same double), null as an
 * empty field (gnuplot's missing value), a name as it is (quoted if it holds a comma or a quote).
 */

#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace ReportCsv
{
  std::string write(const nlohmann::json& table);
}
