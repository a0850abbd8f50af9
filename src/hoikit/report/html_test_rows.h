// For the HTML report's tests: the cells of one table row of a page.
#pragma once

#include <string>

namespace hoikit::testing {

// The HTML of the table row that starts with the cell `first` in the table `id`
// (HtmlTable's data-table), or empty.
inline std::string HtmlTableRow(const std::string& html, const std::string& id,
                                const std::string& first) {
  const std::size_t table = html.find("data-table=\"" + id + "\"");
  if (table == std::string::npos) return {};
  const std::size_t row = html.find("<tr><td>" + first + "</td>", table);
  if (row == std::string::npos) return {};
  return html.substr(row, html.find("</tr>", row) - row);
}

}  // namespace hoikit::testing
