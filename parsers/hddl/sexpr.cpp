#include "parsers/hddl/sexpr.hpp"

#include <fmt/format.h>

#include "support/diagnostic.hpp"

namespace sc::parsers::hddl {
namespace {

bool is_delimiter(char c) {
  return c == '(' || c == ')' || c == ';' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

}  // namespace

std::vector<Sexpr> read_sexprs(uint32_t file) {
  const auto& sm = SourceManager::global();
  const std::string_view text = sm.file(file).text;
  // Line and column are counted as the text is scanned (a '\n' is only ever consumed as
  // white space), not looked up per token.
  uint32_t line = 1;
  size_t line_start = 0;
  auto loc_at = [&](size_t offset) { return SourceLoc{file, line, static_cast<uint32_t>(offset - line_start + 1)}; };
  std::vector<Sexpr> top;
  std::vector<Sexpr> open;  // lists being read, innermost last (an explicit stack: no recursion)
  auto emit = [&](Sexpr s) {
    if (open.empty()) top.push_back(std::move(s));
    else open.back().items.push_back(std::move(s));
  };
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (is_delimiter(c) && c != '(' && c != ')') {
      ++i;
      if (c == '\n') {
        ++line;
        line_start = i;
      }
    } else if (c == '(') {
      if (open.size() >= kMaxNesting)
        throw Error(fmt::format("lists nested deeper than {} levels: expected a ')' before this '('", kMaxNesting), loc_at(i));
      Sexpr list;
      list.is_list = true;
      list.loc = loc_at(i);
      open.push_back(std::move(list));
      ++i;
    } else if (c == ')') {
      if (open.empty()) throw Error("unbalanced ')': expected '(' or an atom before it", loc_at(i));
      Sexpr done = std::move(open.back());
      open.pop_back();
      emit(std::move(done));
      ++i;
    } else {
      if (c == '"' || c == '|' || c == '#' || c == '\'' || c == '`' || c == ',' || c == '\\')
        throw Error(fmt::format("unexpected character '{}': expected a name, a variable, a keyword or a parenthesis", c),
                    loc_at(i));
      const size_t start = i;
      while (i < text.size() && !is_delimiter(text[i])) ++i;
      Sexpr atom;
      atom.atom = text.substr(start, i - start);
      atom.loc = loc_at(start);
      emit(std::move(atom));
    }
  }
  if (!open.empty()) throw Error("unclosed '(': expected ')' before the end of the file", open.back().loc);
  return top;
}

std::string describe(const Sexpr& s) {
  if (s.is_atom()) return fmt::format("'{}'", s.atom);
  if (s.items.empty()) return "'()'";
  if (s.items[0].is_atom()) return fmt::format("'({} ...)'", s.items[0].atom);
  return "a list";
}

}  // namespace sc::parsers::hddl
