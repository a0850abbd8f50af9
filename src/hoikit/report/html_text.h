// The pieces every section of the HTML report (html_report.h) is written with: text
// escaped for HTML, numbers in a fixed format (so a test can find the summary's
// value in the page), tables, and the wrapper of one section, present or absent.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hoikit {

// `text` with & < > " ' replaced by their entities.
std::string HtmlEscape(std::string_view text);

// `value` with `decimals` digits after the point ("0.123"); "–" when not finite.
std::string HtmlNumber(double value, int decimals = 3);
// `fraction` as a percentage, HtmlNumber(100 fraction, decimals).
std::string HtmlPercent(double fraction, int decimals);

// A table: a header row and body rows of cells that are already HTML (escape text
// with HtmlEscape). `id` becomes the table's data-table attribute.
struct HtmlTable {
  std::string id;
  std::string caption;  // plain text
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::string Render() const;
};

// <section id="ID" class="present"><h2>TITLE</h2>BODY</section>.
std::string HtmlSection(const std::string& id, const std::string& title,
                        const std::string& body);
// A section the session lacks: its title and why it is absent (plain text, e.g.
// "results/rig.yaml not found: run `hoikit locate`"), class "absent" with the
// reason in data-absent, so the page and its tests can tell.
std::string HtmlAbsentSection(const std::string& id, const std::string& title,
                              const std::string& reason);
// An absent part inside a present section: <p class="absent">REASON</p>.
std::string HtmlAbsentNote(const std::string& reason);

}  // namespace hoikit
