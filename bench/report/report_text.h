#pragma once
// How `bench report` writes numbers and quotes text: percentages and intervals for tables, and the
// escaping that keeps record fields (encoder specs, task names) and flags from reaching HTML,
// Markdown, CSV, gnuplot or a shell unquoted.

#include "bench/analysis/stats.h"

#include <string>

namespace mb::bench {

/// A fraction as a percentage with one decimal ("85.0" for 0.85).
std::string percentText(double fraction);
/// A number with up to 6 significant digits (printf %.6g), as the CSV files hold them.
std::string numberText(double v);
/// An interval of a fraction in percent: "point [low, high]".
std::string percentCell(const Interval& i);
/// An interval of a probability with two decimals: "point [low, high]".
std::string probabilityCell(const Interval& i);

/// Text for HTML element content or a quoted attribute: < > & " ' as entities.
std::string html(const std::string& s);
/// A CSV field: quoted (with doubled quotes) when it holds a comma, a quote or a line break.
std::string csv(const std::string& s);
/// A Markdown table cell: '|' escaped, line breaks as spaces.
std::string md(const std::string& s);
/// A gnuplot single-quoted string: a quote is written twice; line breaks (which would end the
/// command) become spaces.
std::string gnuplotQuoted(const std::string& s);
/// A POSIX shell single-quoted word.
std::string shellQuoted(const std::string& s);

}  // namespace mb::bench
