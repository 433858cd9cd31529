#include "host/report/report_doc.hpp"

#include <fmt/format.h>

namespace hwsim::host::report {

namespace {

using plot::xml_escape;

// A link inside text: kOpen id kMid text kClose, rendered per format.
constexpr char kOpen = '\x01', kMid = '\x02', kClose = '\x03';
const std::string kContents = "\x04contents\x04";

/// `s` with its links as <a href> and everything else escaped.
std::string html_text(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t a = s.find(kOpen, i);
    o += xml_escape(s.substr(i, a == std::string::npos ? std::string::npos : a - i));
    if (a == std::string::npos) break;
    const std::size_t m = s.find(kMid, a), c = s.find(kClose, m);
    o += fmt::format("<a href=\"#{}\">{}</a>", xml_escape(s.substr(a + 1, m - a - 1)),
                     xml_escape(s.substr(m + 1, c - m - 1)));
    i = c + 1;
  }
  return o;
}

/// `s` with its links as [text](#id); `cell`: '|' escaped and newlines
/// folded, for a table cell.
std::string md_text(const std::string& s, bool cell = false) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    if (ch == kOpen) {
      const std::size_t m = s.find(kMid, i), c = s.find(kClose, m);
      o += "[" + md_text(s.substr(m + 1, c - m - 1), cell) + "](#" + s.substr(i + 1, m - i - 1) + ")";
      i = c;
    } else if (cell && ch == '|') {
      o += "\\|";
    } else if (cell && ch == '\n') {
      o += ' ';
    } else {
      o += ch;
    }
  }
  return o;
}

bool is_verdict(const std::string& v) {
  return v == "holds" || v == "fails" || v == "conditional" || v == "inconclusive";
}

} // namespace

void Doc::heading(int level, const std::string& text, const std::string& id) {
  headings_.push_back({level, text, id});
  html_ += fmt::format("<h{0} id=\"{1}\">{2}</h{0}>\n", level, id, xml_escape(text));
  md_ += fmt::format("\n<a id=\"{}\"></a>\n\n{} {}\n\n", id, std::string(static_cast<std::size_t>(level), '#'), text);
}

void Doc::contents() {
  html_ += kContents;
  md_ += kContents;
}

std::string Doc::link(const std::string& text, const std::string& id) {
  return std::string(1, kOpen) + id + kMid + text + kClose;
}

void Doc::anchor(const std::string& id) {
  html_ += fmt::format("<a id=\"{}\"></a>\n", id);
  md_ += fmt::format("<a id=\"{}\"></a>\n\n", id);
}

void Doc::para(const std::string& text) {
  html_ += "<p>" + html_text(text) + "</p>\n";
  md_ += md_text(text) + "\n\n";
}

void Doc::code(const std::string& text) {
  html_ += "<pre>" + xml_escape(text) + "</pre>\n";
  md_ += "```\n" + text + "\n```\n\n";
}

void Doc::list(const std::vector<std::string>& items, const std::vector<std::string>& ids) {
  html_ += "<ul>\n";
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string id = i < ids.size() ? ids[i] : "";
    html_ += (id.empty() ? "<li>" : fmt::format("<li id=\"{}\">", id)) + html_text(items[i]) + "</li>\n";
    md_ += "- " + (id.empty() ? "" : fmt::format("<a id=\"{}\"></a>", id)) + md_text(items[i]) + "\n";
  }
  html_ += "</ul>\n";
  md_ += "\n";
}

void Doc::table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
                const std::string& cls) {
  html_ += cls.empty() ? "<table>\n<tr>" : "<table class=\"" + cls + "\">\n<tr>";
  md_ += "|";
  for (const auto& h : head) {
    html_ += "<th>" + html_text(h) + "</th>";
    md_ += " " + md_text(h, true) + " |";
  }
  html_ += "</tr>\n";
  md_ += "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) md_ += "---|";
  md_ += "\n";
  for (const auto& r : rows) {
    html_ += "<tr>";
    md_ += "|";
    for (std::size_t i = 0; i < head.size(); ++i) {
      const std::string v = i < r.size() ? r[i] : "";
      html_ += is_verdict(v) ? "<td class=\"" + v + "\">" + v + "</td>" : "<td>" + html_text(v) + "</td>";
      md_ += " " + (is_verdict(v) ? "**" + v + "**" : md_text(v, true)) + " |";
    }
    html_ += "</tr>\n";
    md_ += "\n";
  }
  html_ += "</table>\n";
  md_ += "\n";
}

void Doc::figure(const std::string& file, const std::string& caption) {
  html_ += fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n", xml_escape(file),
                       xml_escape(caption), xml_escape(caption));
  md_ += fmt::format("![{}]({})\n\n*{}*\n\n", caption, file, caption);
}

void Doc::sheet(const std::vector<std::vector<std::pair<std::string, std::string>>>& rows) {
  html_ += "<table class=\"sheet\">\n";
  for (const auto& r : rows) {
    html_ += "<tr>";
    for (const auto& [file, label] : r)
      html_ += fmt::format("<td><figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure></td>",
                           xml_escape(file), xml_escape(label), xml_escape(label));
    html_ += "</tr>\n";
  }
  html_ += "</table>\n";
  for (const auto& r : rows) {
    std::string head = "|", sep = "|", imgs = "|";
    for (const auto& [file, label] : r) {
      head += " " + md_text(label, true) + " |";
      sep += "---|";
      imgs += " ![" + md_text(label, true) + "](" + file + ") |";
    }
    md_ += head + "\n" + sep + "\n" + imgs + "\n\n";
  }
}

std::pair<std::string, std::string> Doc::finish() const {
  // Level 2 as items, level 3 nested under the level 2 before them.
  std::string html = "<nav><h2 id=\"contents\">Contents</h2>\n<ul>\n", md = "\n## Contents\n\n";
  bool open = false;
  for (const Heading& h : headings_) {
    if (h.level == 2) {
      if (open) html += "</ul></li>\n";
      html += fmt::format("<li><a href=\"#{}\">{}</a><ul>\n", h.id, xml_escape(h.text));
      open = true;
      md += fmt::format("- [{}](#{})\n", h.text, h.id);
    } else if (h.level == 3 && open) {
      html += fmt::format("<li><a href=\"#{}\">{}</a></li>\n", h.id, xml_escape(h.text));
      md += fmt::format("  - [{}](#{})\n", h.text, h.id);
    }
  }
  if (open) html += "</ul></li>\n";
  html += "</ul>\n</nav>\n";
  md += "\n";
  // Empty nested lists are legal but noisy: drop them.
  for (std::size_t p; (p = html.find("<ul>\n</ul>")) != std::string::npos;) html.erase(p, 10);
  std::pair<std::string, std::string> out{html_, md_};
  if (const auto p = out.first.find(kContents); p != std::string::npos) out.first.replace(p, kContents.size(), html);
  if (const auto p = out.second.find(kContents); p != std::string::npos) out.second.replace(p, kContents.size(), md);
  return out;
}

} // namespace hwsim::host::report
