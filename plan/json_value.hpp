#pragma once
// A small JSON reader (RFC 8259) for the plans shopchimp writes: values keep their source
// location so that a reader of a JSON format can name file:line:col.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "support/source.hpp"

namespace sc::plan {

struct JsonMember;

struct JsonValue {
  enum Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Null;
  bool boolean = false;
  std::string text;  // String: the decoded text; Number: the literal as written
  std::vector<JsonValue> items;                              // Array
  std::vector<JsonMember> members;                           // Object, in written order
  SourceLoc loc;

  // The member named `key`, nullptr if absent (or not an object).
  [[nodiscard]] const JsonValue* find(std::string_view key) const;
};

// A member of an object. Not a std::pair: clang with libstdc++ 12 refuses a pair holding the
// type being defined (the fuzz build is clang).
struct JsonMember {
  std::string name;
  JsonValue value;
};

// Every top-level value of a file registered in SourceManager::global() (shopchimp writes one
// object per plan, several plans one after the other). sc::Error at the offending character.
std::vector<JsonValue> read_json_values(uint32_t file);

}  // namespace sc::plan
