#include "bench/report/report_text.h"

#include <cstdio>

namespace mb::bench {
namespace {

std::string printed(const char* format, double v) {
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

}  // namespace

std::string percentText(double fraction) { return printed("%.1f", 100.0 * fraction); }
std::string numberText(double v) { return printed("%.6g", v); }
std::string percentCell(const Interval& i) {
  return percentText(i.point) + " [" + percentText(i.low) + ", " + percentText(i.high) + "]";
}
std::string probabilityCell(const Interval& i) {
  return printed("%.2f", i.point) + " [" + printed("%.2f", i.low) + ", " + printed("%.2f", i.high) + "]";
}

std::string html(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string csv(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string md(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : (c == '\n' || c == '\r') ? std::string(" ") : std::string(1, c);
  return o;
}

std::string gnuplotQuoted(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : (c == '\n' || c == '\r') ? std::string(" ") : std::string(1, c);
  return o + "'";
}

std::string shellQuoted(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

}  // namespace mb::bench
