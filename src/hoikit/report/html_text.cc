#include "hoikit/report/html_text.h"

#include <cmath>
#include <fmt/format.h>

namespace hoikit {

std::string HtmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string HtmlNumber(double value, int decimals) {
  if (!std::isfinite(value)) return "\u2013";
  std::string text = fmt::format("{:.{}f}", value, decimals);
  // A value that rounds to zero is "0.000", never "-0.000".
  if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string HtmlPercent(double fraction, int decimals) {
  return HtmlNumber(100.0 * fraction, decimals);
}

std::string HtmlTable::Render() const {
  std::string out = "<table data-table=\"" + HtmlEscape(id) + "\">";
  if (!caption.empty()) out += "<caption>" + HtmlEscape(caption) + "</caption>";
  out += "<thead><tr>";
  for (const std::string& h : header) out += "<th>" + HtmlEscape(h) + "</th>";
  out += "</tr></thead><tbody>";
  for (const std::vector<std::string>& row : rows) {
    out += "<tr>";
    for (const std::string& cell : row) out += "<td>" + cell + "</td>";
    out += "</tr>";
  }
  return out + "</tbody></table>\n";
}

std::string HtmlSection(const std::string& id, const std::string& title,
                        const std::string& body) {
  return "<section id=\"" + id + "\" class=\"present\"><h2>" + HtmlEscape(title) +
         "</h2>\n" + body + "</section>\n";
}

std::string HtmlAbsentSection(const std::string& id, const std::string& title,
                              const std::string& reason) {
  return "<section id=\"" + id + "\" class=\"absent\" data-absent=\"" +
         HtmlEscape(reason) + "\"><h2>" + HtmlEscape(title) + "</h2>" +
         HtmlAbsentNote(reason) + "</section>\n";
}

std::string HtmlAbsentNote(const std::string& reason) {
  return "<p class=\"absent\">Absent: " + HtmlEscape(reason) + "</p>\n";
}

}  // namespace hoikit
