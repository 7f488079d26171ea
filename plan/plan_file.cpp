#include "plan/plan_file.hpp"

#include <algorithm>
#include <string_view>

#include "plan/ipc_reader.hpp"
#include "plan/json_reader.hpp"
#include "plan/plan_reader.hpp"
#include "support/source.hpp"

namespace sc::plan {

namespace {

PlanFormat detect(std::string_view text) {
  // The first character that is neither blank nor in a ';' comment line: JSON starts with an
  // object (or null when no plan was found); Lisp plans start with '(' or NIL.
  size_t i = 0;
  while (i < text.size()) {
    char c = text[i];
    if (c == ';') {
      i = text.find('\n', i);
      if (i == std::string_view::npos) break;
    } else if (c != ' ' && c != '\t' && c != '\r' && c != '\n') {
      if (c == '{' || text.substr(i, 4) == "null") return PlanFormat::Json;
      break;
    }
    ++i;
  }
  for (size_t line = 0; line < text.size();) {
    size_t end = std::min(text.find('\n', line), text.size());
    std::string_view content = text.substr(line, end - line);
    while (!content.empty() && (content.back() == '\r' || content.back() == ' ')) content.remove_suffix(1);
    if (content == "==>") return PlanFormat::Ipc;
    line = end + 1;
  }
  return PlanFormat::Shop;
}

}  // namespace

Plan load_plan_file(const std::string& path, size_t which, PlanFormat* format) {
  return read_plan_source(SourceManager::global().load(path), which, format);
}

Plan read_plan_source(uint32_t file, size_t which, PlanFormat* format) {
  const PlanFormat f = detect(SourceManager::global().file(file).text);
  if (format != nullptr) *format = f;
  switch (f) {
    case PlanFormat::Json: return read_json_plan(file, which);
    case PlanFormat::Ipc: return read_ipc_plan(file);
    case PlanFormat::Shop: break;
  }
  return read_shop_plan(file, which);
}

}  // namespace sc::plan
