#include "test_support.hpp"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/source.hpp"

namespace sc::plan::test {

uint32_t add_source(const std::string& name, const std::string& text) {
  return SourceManager::global().add(name, text);
}

namespace {

// Recursive-descent JSON syntax check following RFC 8259.
class JsonChecker {
 public:
  explicit JsonChecker(std::string_view text) : text_(text) {}

  std::string check() {
    try {
      value();
      blanks();
      if (pos_ != text_.size()) fail("trailing characters");
    } catch (const std::string& error) {
      return error;
    }
    return {};
  }

 private:
  [[noreturn]] void fail(const char* what) const { throw fmt::format("{} at offset {}", what, pos_); }
  [[nodiscard]] char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void blanks() {
    while (pos_ < text_.size() && (peek() == ' ' || peek() == '\n' || peek() == '\t' || peek() == '\r')) ++pos_;
  }
  void expect(char c) {
    if (peek() != c) fail("unexpected character");
    ++pos_;
  }
  void literal(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) fail("bad literal");
    pos_ += word.size();
  }
  void value() {
    blanks();
    char c = peek();
    if (c == '{') {
      object();
    } else if (c == '[') {
      array();
    } else if (c == '"') {
      string();
    } else if (c == 't') {
      literal("true");
    } else if (c == 'f') {
      literal("false");
    } else if (c == 'n') {
      literal("null");
    } else {
      number();
    }
    blanks();
  }
  void object() {
    expect('{');
    blanks();
    if (peek() == '}') {
      ++pos_;
      return;
    }
    while (true) {
      blanks();
      string();
      blanks();
      expect(':');
      value();
      if (peek() == '}') break;
      expect(',');
    }
    ++pos_;
  }
  void array() {
    expect('[');
    blanks();
    if (peek() == ']') {
      ++pos_;
      return;
    }
    while (true) {
      value();
      if (peek() == ']') break;
      expect(',');
    }
    ++pos_;
  }
  void string() {
    expect('"');
    while (true) {
      if (pos_ >= text_.size()) fail("unterminated string");
      auto c = static_cast<unsigned char>(text_[pos_++]);
      if (c == '"') return;
      if (c < 0x20) fail("raw control character in string");
      if (c != '\\') continue;
      char e = peek();
      ++pos_;
      if (e == 'u') {
        for (int k = 0; k < 4; ++k, ++pos_)
          if (std::isxdigit(static_cast<unsigned char>(peek())) == 0) fail("bad \\u escape");
      } else if (std::string_view("\"\\/bfnrt").find(e) == std::string_view::npos) {
        fail("bad escape");
      }
    }
  }
  void digits() {
    if (std::isdigit(static_cast<unsigned char>(peek())) == 0) fail("digit expected");
    while (std::isdigit(static_cast<unsigned char>(peek())) != 0) ++pos_;
  }
  void number() {
    if (peek() == '-') ++pos_;
    if (peek() == '0')
      ++pos_;
    else
      digits();
    if (peek() == '.') {
      ++pos_;
      digits();
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      digits();
    }
  }

  std::string_view text_;
  size_t pos_ = 0;
};

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == ':' || c == '.';
}

}  // namespace

std::string json_syntax_error(std::string_view text) { return JsonChecker(text).check(); }

std::string xml_syntax_error(std::string_view text) {
  std::vector<std::string> open;
  size_t i = 0;
  if (text.substr(0, 5) == "<?xml") i = text.find("?>") + 2;
  while (i < text.size()) {
    char c = text[i];
    if (c == '&') {
      size_t semi = text.find(';', i);
      std::string_view entity = text.substr(i, semi == std::string_view::npos ? 0 : semi - i + 1);
      if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;" && entity != "&apos;")
        return fmt::format("bad entity at offset {}", i);
      i = semi + 1;
      continue;
    }
    if (c != '<') {
      if (c == '>') return fmt::format("raw '>' at offset {}", i);
      ++i;
      continue;
    }
    bool closing = i + 1 < text.size() && text[i + 1] == '/';
    size_t j = i + (closing ? 2 : 1);
    size_t name_start = j;
    while (j < text.size() && is_name_char(text[j])) ++j;
    std::string name(text.substr(name_start, j - name_start));
    if (name.empty()) return fmt::format("tag without name at offset {}", i);
    // Attributes: name="value" with no '<' inside.
    while (j < text.size() && text[j] != '>' && text[j] != '/') {
      if (text[j] == ' ' || text[j] == '\n') {
        ++j;
        continue;
      }
      size_t attr = j;
      while (j < text.size() && is_name_char(text[j])) ++j;
      if (j == attr || j + 1 >= text.size() || text[j] != '=' || text[j + 1] != '"')
        return fmt::format("bad attribute in <{}> at offset {}", name, attr);
      size_t end = text.find('"', j + 2);
      if (end == std::string_view::npos) return "unterminated attribute";
      if (text.substr(j + 2, end - j - 2).find('<') != std::string_view::npos)
        return fmt::format("'<' in attribute of <{}>", name);
      j = end + 1;
    }
    if (j >= text.size()) return fmt::format("unterminated tag <{}>", name);
    bool self_closing = text[j] == '/';
    if (self_closing) {
      if (closing || j + 1 >= text.size() || text[j + 1] != '>') return fmt::format("bad tag end <{}>", name);
      ++j;
    }
    if (closing) {
      if (open.empty() || open.back() != name) return fmt::format("</{}> closes <{}>", name, open.empty() ? "" : open.back());
      open.pop_back();
    } else if (!self_closing) {
      open.push_back(name);
    }
    i = j + 1;
  }
  if (!open.empty()) return fmt::format("<{}> never closed", open.back());
  return {};
}

size_t count(std::string_view haystack, std::string_view needle) {
  size_t n = 0;
  for (size_t at = haystack.find(needle); at != std::string_view::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

bool exists(const std::string& path) { return std::filesystem::exists(path); }

std::vector<std::map<std::string, std::string>> read_tsv(const std::string& path) {
  std::istringstream in(read_file(path));
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    size_t start = 0;
    while (true) {
      size_t tab = text.find('\t', start);
      fields.push_back(text.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
      if (tab == std::string::npos) return fields;
      start = tab + 1;
    }
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto fields = split(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size(); ++i) row[header[i]] = i < fields.size() ? fields[i] : "";
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string shared_dir() { return SHOPCHIMP_SHARED_DIR; }

Action make_action(std::string name, std::vector<std::string> args, std::vector<std::string> resources) {
  Action action;
  action.name = std::move(name);
  action.args = std::move(args);
  action.resources = std::move(resources);
  return action;
}

}  // namespace sc::plan::test
