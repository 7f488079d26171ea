#include "parsers/lisp_reader.hpp"

#include <algorithm>
#include <cctype>

#include "parsers/lisp_number.hpp"
#include "support/diagnostic.hpp"

namespace sc::parsers {

using lisp::Heap;
using lisp::Value;

namespace {

constexpr int kMaxDepth = 1000;  // deeper nesting is reported instead of overflowing the stack (SHOP files nest < 50)

bool is_whitespace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool is_terminating(char c) {
  return is_whitespace(c) || c == '(' || c == ')' || c == '\'' || c == '"' || c == ';' || c == '`' || c == ',';
}

std::string describe_char(char c) {
  if (c == '\n') return "end of line";
  return fmt::format("'{}'", c);
}

class Reader {
 public:
  Reader(uint32_t file, const LispReaderOptions& options)
      : file_(file), text_(SourceManager::global().file(file).text), options_(options) {}

  std::vector<LispForm> read_all() {
    std::vector<LispForm> forms;
    while (true) {
      skip_atmosphere();
      if (at_end()) break;
      if (peek() == ')') fail(here(), "expected the start of a form but found an unmatched ')'");
      SourceLoc loc = here();
      auto value = read_datum(0);
      if (value) forms.push_back({*value, loc});
    }
    return forms;
  }

 private:
  [[nodiscard]] bool at_end() const { return pos_ >= text_.size(); }
  [[nodiscard]] char peek() const { return text_[pos_]; }
  // The position as SourceManager::locate gives it. The reader only moves forward, so the
  // line is counted here as it goes instead of asking the SourceManager (a lock and a binary
  // search of the line table for every datum: an eighth of what a fuzz input of the SHOP
  // loader cost).
  [[nodiscard]] SourceLoc here() const {
    for (const size_t end = std::min(pos_, text_.size()); counted_ < end; ++counted_) {
      if (text_[counted_] == '\n') {
        ++line_;
        line_start_ = counted_ + 1;
      }
    }
    return SourceLoc{file_, line_, static_cast<uint32_t>(pos_ - line_start_ + 1)};
  }
  [[noreturn]] void fail(SourceLoc loc, const std::string& message) const { throw Error(message, loc); }

  void skip_atmosphere() {
    while (!at_end()) {
      char c = peek();
      if (is_whitespace(c)) {
        ++pos_;
      } else if (c == ';') {
        while (!at_end() && peek() != '\n') ++pos_;
      } else if (c == '#' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '|') {
        skip_block_comment();
      } else {
        break;
      }
    }
  }

  void skip_block_comment() {
    SourceLoc start = here();
    pos_ += 2;
    int depth = 1;
    while (depth > 0) {
      if (pos_ + 1 >= text_.size()) fail(start, "expected '|#' to close this block comment but found end of file");
      if (text_[pos_] == '|' && text_[pos_ + 1] == '#') {
        --depth;
        pos_ += 2;
      } else if (text_[pos_] == '#' && text_[pos_ + 1] == '|') {
        ++depth;
        pos_ += 2;
      } else {
        ++pos_;
      }
    }
  }

  // Reads one datum; returns nullopt when the datum was suppressed (#+/#- false).
  std::optional<Value> read_datum(int depth) {
    if (depth > kMaxDepth) fail(here(), "nesting too deep (more than 1000 levels)");
    skip_atmosphere();
    SourceLoc loc = here();
    if (at_end()) fail(loc, "expected a form but found end of file");
    char c = peek();
    switch (c) {
      case '(': return read_list(depth);
      case ')': fail(loc, "expected a form but found ')'");
      case '\'': ++pos_; return wrap(lisp::S::QUOTE, depth, loc);
      case '`': ++pos_; return wrap(lisp::S::QUASIQUOTE, depth, loc);
      case ',':
        ++pos_;
        if (!at_end() && peek() == '@') {
          ++pos_;
          return wrap(lisp::S::UNQUOTE_SPLICING, depth, loc);
        }
        return wrap(lisp::S::UNQUOTE, depth, loc);
      case '"': return read_string();
      case '#': return read_dispatch(depth);
      default: return read_token();
    }
  }

  // Reads a datum that must be present (after a prefix character).
  Value read_required(int depth, SourceLoc prefix_loc) {
    while (true) {
      skip_atmosphere();
      if (at_end() || peek() == ')')
        fail(prefix_loc, fmt::format("expected a form after this prefix but found {}",
                                     at_end() ? std::string("end of file") : std::string("')'")));
      if (auto v = read_datum(depth + 1)) return *v;
    }
  }

  Value wrap(lisp::SymbolId head, int depth, SourceLoc loc) {
    SourceLoc inner_loc = here();
    skip_atmosphere();
    inner_loc = here();
    Value inner = read_required(depth, loc);
    auto& heap = Heap::global();
    return heap.cons(Value::symbol(head), heap.cons(inner, lisp::NIL, inner_loc), loc);
  }

  Value read_list(int depth) {
    SourceLoc open = here();
    ++pos_;
    std::vector<std::pair<Value, SourceLoc>> items;
    Value tail = lisp::NIL;
    while (true) {
      skip_atmosphere();
      if (at_end())
        fail(open, "expected ')' to close this list but found end of file");
      if (peek() == ')') {
        ++pos_;
        break;
      }
      SourceLoc loc = here();
      if (peek() == '.' && pos_ + 1 < text_.size() && is_terminating(text_[pos_ + 1])) {
        if (items.empty()) fail(loc, "expected a form before the consing dot");
        ++pos_;
        tail = read_required(depth, loc);
        skip_atmosphere();
        if (at_end() || peek() != ')')
          fail(here(), fmt::format("expected ')' after the dotted tail but found {}",
                                   at_end() ? std::string("end of file") : describe_char(peek())));
        ++pos_;
        break;
      }
      if (auto v = read_datum(depth + 1)) items.emplace_back(*v, loc);
    }
    Value result = tail;
    for (auto it = items.rbegin(); it != items.rend(); ++it) result = Heap::global().cons(it->first, result, it->second);
    return result;
  }

  Value read_string() {
    SourceLoc open = here();
    ++pos_;
    std::string text;
    while (true) {
      if (at_end()) fail(open, "expected '\"' to close this string but found end of file");
      char c = text_[pos_++];
      if (c == '"') break;
      if (c == '\\') {
        if (at_end()) fail(open, "expected '\"' to close this string but found end of file");
        c = text_[pos_++];
      }
      text.push_back(c);
    }
    return Heap::global().string(std::move(text));
  }

  std::optional<Value> read_dispatch(int depth) {
    SourceLoc loc = here();
    if (pos_ + 1 >= text_.size()) fail(loc, "expected a dispatch character after '#' but found end of file");
    char sub = text_[pos_ + 1];
    switch (sub) {
      case '\'': pos_ += 2; return wrap(lisp::S::FUNCTION, depth, loc);
      case ':': {  // uninterned symbol: only used in package definitions; read as a symbol
        pos_ += 2;
        return read_token();
      }
      case '.': {
        pos_ += 2;
        Value form = read_required(depth, loc);
        if (!options_.read_eval) fail(loc, "read-time evaluation (#.) is not available here");
        return options_.read_eval(form, loc);
      }
      case '+':
      case '-': {
        pos_ += 2;
        Value feature = read_required(depth, loc);
        Value form = read_required(depth, loc);
        bool keep = feature_true(feature, loc) == (sub == '+');
        if (keep) return form;
        return std::nullopt;
      }
      default:
        fail(loc, fmt::format("unsupported reader syntax '#{}' (supported: #' #: #. #+ #- #| |#)", sub));
    }
  }

  // Feature expressions: the features of the SBCL build SHOP files were written for.
  bool feature_true(Value f, SourceLoc loc) const {
    if (f.is_symbol()) {
      std::string name = lisp::symbol_name(f);
      if (!name.empty() && name[0] == ':') name.erase(0, 1);
      for (const char* feature : {"SBCL", "COMMON-LISP", "ANSI-CL", "X86-64", "64-BIT", "LINUX", "UNIX", "SHOP3", "SHOP2"})
        if (name == feature) return true;
      return false;
    }
    if (f.is_cons()) {
      std::string op = lisp::car(f).is_symbol() ? lisp::symbol_name(lisp::car(f)) : "";
      if (!op.empty() && op[0] == ':') op.erase(0, 1);
      Value args = lisp::cdr(f);
      if (op == "NOT") return !feature_true(lisp::car(args), loc);
      if (op == "AND" || op == "OR") {
        for (Value a : lisp::ListRange(args)) {
          bool t = feature_true(a, loc);
          if (op == "AND" && !t) return false;
          if (op == "OR" && t) return true;
        }
        return op == "AND";
      }
    }
    fail(loc, "expected a feature expression (symbol, (:not f), (:and ...), (:or ...))");
  }

  Value read_token() {
    SourceLoc loc = here();
    std::string name;
    bool escaped = false;
    size_t package_marker = std::string::npos;  // position in `name` after the last ':' run
    size_t markers = 0;
    while (!at_end()) {
      char c = peek();
      if (c == '|') {
        escaped = true;
        ++pos_;
        while (true) {
          if (at_end()) fail(loc, "expected '|' to close this escaped symbol but found end of file");
          char e = text_[pos_++];
          if (e == '|') break;
          if (e == '\\') {
            if (at_end()) fail(loc, "expected '|' to close this escaped symbol but found end of file");
            e = text_[pos_++];
          }
          name.push_back(e);
        }
        continue;
      }
      if (c == '\\') {
        escaped = true;
        ++pos_;
        if (at_end()) fail(loc, "expected a character after '\\' but found end of file");
        name.push_back(text_[pos_++]);
        continue;
      }
      if (is_terminating(c)) break;
      ++pos_;
      if (c == ':') {
        ++markers;
        package_marker = name.size() + 1;
      }
      name.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
    }
    if (!escaped) {
      try {
        if (auto number = parse_lisp_number(name)) return *number;
      } catch (const Error& e) {
        fail(loc, e.what());
      }
      if (name == ".") fail(loc, "expected a form but found a consing dot outside a list");
    }
    // Package prefixes: "PKG:NAME" and "PKG::NAME" name NAME; ":NAME" is a keyword.
    if (markers > 0 && package_marker != std::string::npos && name[0] != ':') {
      name.erase(0, package_marker);
      if (!name.empty() && name[0] == ':') name.erase(0, 1);
    }
    if (name.empty()) fail(loc, "expected a symbol name");
    return Value::symbol(lisp::intern(name));
  }

  uint32_t file_;
  const std::string& text_;
  const LispReaderOptions& options_;
  size_t pos_ = 0;
  // here(): the text before counted_ is counted, line_ (from 1) starts at line_start_.
  mutable size_t counted_ = 0;
  mutable uint32_t line_ = 1;
  mutable size_t line_start_ = 0;
};

}  // namespace

std::vector<LispForm> read_lisp_forms(uint32_t file, const LispReaderOptions& options) {
  return Reader(file, options).read_all();
}

std::vector<LispForm> read_lisp_string(const std::string& name, const std::string& text,
                                       const LispReaderOptions& options) {
  return read_lisp_forms(SourceManager::global().add(name, text), options);
}

std::vector<LispForm> read_lisp_file(const std::string& path, const LispReaderOptions& options) {
  return read_lisp_forms(SourceManager::global().load(path), options);
}

}  // namespace sc::parsers
