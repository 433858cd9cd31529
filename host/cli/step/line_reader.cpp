#include "host/cli/step/line_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <histedit.h>
#include <istream>

namespace hwsim::host::step {

std::string common_prefix(const std::vector<std::string>& v) {
  if (v.empty()) return "";
  std::string p = v[0];
  for (const std::string& s : v) {
    std::size_t n = 0;
    while (n < p.size() && n < s.size() && p[n] == s[n]) ++n;
    p.resize(n);
  }
  return p;
}

namespace {

class StreamReader final : public LineReader {
public:
  explicit StreamReader(std::istream& in) : in_(in) {}
  Read read(const std::string&, std::string& line) override {
    if (!std::getline(in_, line)) return Read::end;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return Read::line;
  }

private:
  std::istream& in_;
};

// The characters of a word to complete: a signal's path, a command.
bool word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '*' || c == '/';
}

class TerminalReader final : public LineReader {
public:
  explicit TerminalReader(Complete complete) : complete_(std::move(complete)) {
    el_ = el_init("hwsim", stdin, stdout, stderr);
    hist_ = history_init();
    HistEvent ev;
    history(hist_, &ev, H_SETSIZE, 1000);
    history(hist_, &ev, H_SETUNIQUE, 1);
    el_set(el_, EL_EDITOR, "emacs");
    el_set(el_, EL_HIST, history, hist_);
    el_set(el_, EL_CLIENTDATA, this);
    el_set(el_, EL_PROMPT, &TerminalReader::prompt_of);
    el_set(el_, EL_ADDFN, "hwsim-complete", "complete a command or signal name", &TerminalReader::on_tab);
    el_set(el_, EL_BIND, "^I", "hwsim-complete", nullptr);
    el_source(el_, nullptr); // the user's ~/.editrc, as other libedit programs read it
  }
  ~TerminalReader() override {
    el_end(el_);
    history_end(hist_);
  }

  Read read(const std::string& prompt, std::string& line) override {
    prompt_ = prompt;
    int n = 0;
    errno = 0;
    const char* text = el_gets(el_, &n);
    if (text == nullptr) {
      if (n < 0 && errno == EINTR) {
        std::fputc('\n', stdout);
        return Read::interrupted;
      }
      std::fputc('\n', stdout); // Ctrl-D: end the prompt's line
      return Read::end;
    }
    line.assign(text, static_cast<std::size_t>(n));
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) {
      HistEvent ev;
      history(hist_, &ev, H_ENTER, line.c_str());
    }
    return Read::line;
  }

private:
  static TerminalReader& self(EditLine* el) {
    void* p = nullptr;
    el_get(el, EL_CLIENTDATA, &p);
    return *static_cast<TerminalReader*>(p);
  }
  static const char* prompt_of(EditLine* el) { return self(el).prompt_.c_str(); }
  static unsigned char on_tab(EditLine* el, int) { return self(el).tab(); }

  unsigned char tab() {
    const LineInfo* li = el_line(el_);
    const std::string before(li->buffer, li->cursor);
    std::size_t start = before.size();
    while (start > 0 && word_char(before[start - 1])) --start;
    const std::string word = before.substr(start);
    std::vector<std::string> all = complete_(before.substr(0, start), word), hits;
    for (std::string& c : all)
      if (c.rfind(word, 0) == 0) hits.push_back(std::move(c));
    std::sort(hits.begin(), hits.end());
    hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
    if (hits.empty()) return CC_REFRESH_BEEP;
    if (hits.size() == 1) {
      // A whole word: a space after it, so the next word can be typed.
      const std::string rest = hits[0].substr(word.size()) + (hits[0].back() == '.' ? "" : " ");
      el_insertstr(el_, rest.c_str());
      return CC_REFRESH;
    }
    const std::string common = common_prefix(hits);
    if (common.size() > word.size()) {
      el_insertstr(el_, common.substr(word.size()).c_str());
      return CC_REFRESH;
    }
    // Nothing to add: list the candidates under the line, in columns.
    std::size_t w = 0;
    for (const auto& h : hits) w = std::max(w, h.size());
    const std::size_t cols = std::max<std::size_t>(1, 78 / (w + 2));
    std::fputc('\n', stdout);
    for (std::size_t i = 0; i < hits.size(); ++i)
      std::fprintf(stdout, "%-*s%s", static_cast<int>(w + 2), hits[i].c_str(),
                   (i + 1) % cols == 0 || i + 1 == hits.size() ? "\n" : "");
    return CC_REDISPLAY;
  }

  Complete complete_;
  EditLine* el_ = nullptr;
  History* hist_ = nullptr;
  std::string prompt_;
};

} // namespace

std::unique_ptr<LineReader> stream_reader(std::istream& in) { return std::make_unique<StreamReader>(in); }
std::unique_ptr<LineReader> terminal_reader(Complete complete) {
  return std::make_unique<TerminalReader>(std::move(complete));
}

} // namespace hwsim::host::step
