#include "plan/json_value.hpp"

#include <fmt/format.h>

#include "support/diagnostic.hpp"

namespace sc::plan {

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const auto& [name, value] : members)
    if (name == key) return &value;
  return nullptr;
}

namespace {

class JsonParser {
 public:
  explicit JsonParser(uint32_t file) : file_(file), text_(SourceManager::global().file(file).text) {}

  std::vector<JsonValue> all() {
    std::vector<JsonValue> values;
    for (skip_space(); at_ < text_.size(); skip_space()) values.push_back(value(0));
    return values;
  }

 private:
  static constexpr int kMaxDepth = 256;  // nesting deeper than any plan: an error, not a stack overflow

  [[noreturn]] void fail(const std::string& what) const {
    std::string found = at_ < text_.size() ? fmt::format("'{}'", text_[at_]) : "the end of the file";
    throw Error(fmt::format("expected {} but found {}", what, found), SourceManager::global().locate(file_, at_));
  }
  void skip_space() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\n' || text_[at_] == '\r')) ++at_;
  }
  bool eat(char c) {
    skip_space();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  void expect(char c, const char* what) {
    if (!eat(c)) fail(what);
  }
  bool literal(std::string_view word) {
    if (text_.substr(at_, word.size()) != word) return false;
    at_ += word.size();
    return true;
  }

  JsonValue value(int depth) {
    if (depth > kMaxDepth) fail("at most 256 nested arrays and objects");
    skip_space();
    JsonValue v;
    v.loc = SourceManager::global().locate(file_, at_);
    if (at_ >= text_.size()) fail("a JSON value");
    char c = text_[at_];
    if (c == '{') {
      ++at_;
      v.kind = JsonValue::Object;
      if (eat('}')) return v;
      do {
        skip_space();
        if (at_ >= text_.size() || text_[at_] != '"') fail("a member name in double quotes");
        std::string key = string_body();
        expect(':', "':' after a member name");
        v.members.push_back({std::move(key), value(depth + 1)});
      } while (eat(','));
      expect('}', "',' or '}' in an object");
    } else if (c == '[') {
      ++at_;
      v.kind = JsonValue::Array;
      if (eat(']')) return v;
      do v.items.push_back(value(depth + 1));
      while (eat(','));
      expect(']', "',' or ']' in an array");
    } else if (c == '"') {
      v.kind = JsonValue::String;
      v.text = string_body();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      v.kind = JsonValue::Number;
      v.text = number();
    } else if (literal("null")) {
      v.kind = JsonValue::Null;
    } else if (literal("true")) {
      v.kind = JsonValue::Bool;
      v.boolean = true;
    } else if (literal("false")) {
      v.kind = JsonValue::Bool;
    } else {
      fail("a JSON value");
    }
    return v;
  }

  std::string number() {
    size_t start = at_;
    auto digits = [&] {
      size_t from = at_;
      while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') ++at_;
      if (at_ == from) fail("a digit");
    };
    if (text_[at_] == '-') ++at_;
    digits();
    if (at_ < text_.size() && text_[at_] == '.') {
      ++at_;
      digits();
    }
    if (at_ < text_.size() && (text_[at_] == 'e' || text_[at_] == 'E')) {
      ++at_;
      if (at_ < text_.size() && (text_[at_] == '+' || text_[at_] == '-')) ++at_;
      digits();
    }
    return std::string(text_.substr(start, at_ - start));
  }

  unsigned hex4() {
    unsigned code = 0;
    for (int i = 0; i < 4; ++i, ++at_) {
      char h = at_ < text_.size() ? text_[at_] : '\0';
      int d = h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10 : h >= 'A' && h <= 'F' ? h - 'A' + 10 : -1;
      if (d < 0) fail("four hexadecimal digits after \\u");
      code = code * 16 + static_cast<unsigned>(d);
    }
    return code;
  }

  static void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  // At the opening quote; returns the decoded text and leaves the position after the closing one.
  std::string string_body() {
    ++at_;
    std::string out;
    for (;;) {
      if (at_ >= text_.size()) fail("'\"' to end the string");
      char c = text_[at_];
      if (c == '"') {
        ++at_;
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) fail("no control character in a string (escape it)");
      ++at_;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= text_.size()) fail("an escape after '\\'");
      char e = text_[at_++];
      switch (e) {
        case '"': case '\\': case '/': out += e; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned code = hex4();
          if (code >= 0xD800 && code < 0xDC00 && text_.substr(at_, 2) == "\\u") {
            at_ += 2;
            unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("a low surrogate after a high surrogate");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          }
          append_utf8(out, code);
          break;
        }
        default:
          --at_;
          fail("one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u");
      }
    }
  }

  uint32_t file_;
  std::string_view text_;
  size_t at_ = 0;
};

}  // namespace

std::vector<JsonValue> read_json_values(uint32_t file) { return JsonParser(file).all(); }

}  // namespace sc::plan
