// The report page, written as HTML and Markdown side by side: headings with
// anchors and a contents list made from them, paragraphs, lists and tables
// whose text may hold links to those anchors, figures and the contact sheet.
#pragma once

#include "host/image/image.hpp"
#include "host/report/plot.hpp"

#include <string>
#include <utility>
#include <vector>

namespace hwsim::host::report {

class Doc {
public:
  void heading(int level, const std::string& text, const std::string& id);
  /// Where the contents list goes: every level-2 and level-3 heading, as
  /// links, filled in by finish().
  void contents();
  /// Text for para(), list() and table() cells: `text` as a link to the
  /// heading (or anchor) `id`.
  static std::string link(const std::string& text, const std::string& id);
  /// An anchor at this point of the page (for a link to something that is
  /// not a heading).
  void anchor(const std::string& id);
  void para(const std::string& text);
  void code(const std::string& text);
  /// Items; `ids` (if given) anchors each item.
  void list(const std::vector<std::string>& items, const std::vector<std::string>& ids = {});
  /// A cell reading holds, fails, conditional or inconclusive is coloured.
  void table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
             const std::string& cls = "");
  void figure(const std::string& file, const std::string& caption);
  /// A grid of labelled images (the contact sheet), one row a vector.
  void sheet(const std::vector<std::vector<std::pair<std::string, std::string>>>& rows);

  /// The page with the contents list in place: {html body, markdown}.
  std::pair<std::string, std::string> finish() const;

private:
  struct Heading {
    int level;
    std::string text, id;
  };
  std::vector<Heading> headings_;
  std::string html_, md_;
};

/// Files to write, in memory until everything is computed.
struct Output {
  std::vector<std::pair<std::string, std::string>> text; // name, content
  std::vector<std::pair<std::string, render::Image>> png;
  void svg(const std::string& name, const plot::Plot& p) { text.emplace_back(name, plot::to_svg(p)); }
};

} // namespace hwsim::host::report
