#include "plan/plan_sexp.hpp"

#include <string_view>

#include "support/diagnostic.hpp"

namespace sc::plan {

namespace {

class SexpReader {
 public:
  explicit SexpReader(uint32_t file)
      : file_(file), text_(SourceManager::global().file(file).text) {}

  std::vector<Sexp> read_all() {
    std::vector<Sexp> data;
    for (skip_blanks(); pos_ < text_.size(); skip_blanks()) {
      if (text_[pos_] == ')') fail(pos_, "unexpected ')' with no list open");
      data.push_back(read_datum());
    }
    return data;
  }

 private:
  [[noreturn]] void fail(size_t at, const std::string& message) const {
    throw Error(message, SourceManager::global().locate(file_, at));
  }

  void skip_blanks() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f') {
        ++pos_;
      } else if (c == ';') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (text_.substr(pos_, 2) == "#|") {
        size_t end = text_.find("|#", pos_ + 2);
        if (end == std::string_view::npos) fail(pos_, "block comment '#|' is never closed by '|#'");
        pos_ = end + 2;
      } else {
        return;
      }
    }
  }

  Sexp read_datum() {
    size_t start = pos_;
    // Plans nest a few levels; a bound keeps hostile input from exhausting the stack.
    if (depth_ >= kMaxDepth) fail(start, "lists nested more than 1000 deep");
    Sexp datum;
    datum.loc = SourceManager::global().locate(file_, start);
    char c = text_[pos_];
    if (c == '(') {
      datum.is_list = true;
      ++pos_;
      ++depth_;
      for (skip_blanks(); pos_ < text_.size() && text_[pos_] != ')'; skip_blanks())
        datum.items.push_back(read_datum());
      --depth_;
      if (pos_ >= text_.size()) fail(start, "list opened here is never closed: expected ')'");
      ++pos_;
      return datum;
    }
    if (c == '\'' || c == '`' || c == ',')
      fail(start, std::string("expected an action or an argument, found the quote character '") +
                      c + "' (plans hold ground data only)");
    datum.atom = read_atom_text();
    return datum;
  }

  // An atom runs to the next blank or parenthesis; "..." and |...| may contain either, with
  // backslash escapes inside.
  std::string read_atom_text() {
    size_t start = pos_;
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '"' || c == '|') {
        skip_delimited(c);
        continue;
      }
      if (c == '(' || c == ')' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' ||
          c == ';')
        break;
      ++pos_;
    }
    return std::string(text_.substr(start, pos_ - start));
  }

  void skip_delimited(char delimiter) {
    size_t open = pos_++;
    while (pos_ < text_.size() && text_[pos_] != delimiter) pos_ += text_[pos_] == '\\' ? 2 : 1;
    if (pos_ >= text_.size())
      fail(open, std::string(delimiter == '"' ? "string" : "|symbol|") +
                     " opened here is never closed: expected " + delimiter);
    ++pos_;
  }

  uint32_t file_;
  std::string_view text_;
  size_t pos_ = 0;
  static constexpr int kMaxDepth = 1000;
  int depth_ = 0;
};

}  // namespace

std::vector<Sexp> read_sexps(uint32_t file) { return SexpReader(file).read_all(); }

std::string sexp_text(const Sexp& sexp) {
  if (!sexp.is_list) return sexp.atom;
  std::string text = "(";
  for (size_t i = 0; i < sexp.items.size(); ++i) {
    if (i > 0) text += ' ';
    text += sexp_text(sexp.items[i]);
  }
  text += ')';
  return text;
}

}  // namespace sc::plan
