#include "plan/resource_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <set>

#include "plan/plan_text.hpp"
#include "support/diagnostic.hpp"

namespace sc::plan {

namespace {

struct Field {
  std::string_view text;
  size_t offset;
};

// The fields of every non-blank line of a file, comments removed.
std::vector<std::vector<Field>> table_lines(std::string_view text) {
  std::vector<std::vector<Field>> lines;
  size_t line_start = 0;
  while (line_start < text.size()) {
    size_t line_end = std::min(text.find('\n', line_start), text.size());
    size_t content_end = std::min(text.find('#', line_start), line_end);
    std::vector<Field> fields;
    size_t i = line_start;
    while (i < content_end) {
      while (i < content_end && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
      size_t start = i;
      while (i < content_end && text[i] != ' ' && text[i] != '\t' && text[i] != '\r') ++i;
      if (i > start) fields.push_back(Field{text.substr(start, i - start), start});
    }
    if (!fields.empty()) lines.push_back(std::move(fields));
    line_start = line_end + 1;
  }
  return lines;
}

SourceLoc where(uint32_t file, const Field& field) {
  return SourceManager::global().locate(file, field.offset);
}

// Durations are summed along plans: with at most kMaxDuration per step a plan of a million
// steps still fits in int64_t, where 9223372036854775807 twice would overflow.
constexpr int64_t kMaxDuration = 1'000'000'000'000;

int64_t parse_duration(uint32_t file, const Field& field) {
  int64_t value = 0;
  const char* end = field.text.data() + field.text.size();
  auto [ptr, ec] = std::from_chars(field.text.data(), end, value);
  if ((ec != std::errc{} && ec != std::errc::result_out_of_range) || ptr != end || value < 0)
    throw Error(fmt::format("expected a duration (a non-negative integer), found '{}'", field.text),
                where(file, field));
  if (ec == std::errc::result_out_of_range || value > kMaxDuration)
    throw Error(fmt::format("duration {} exceeds the largest supported, {}", field.text, kMaxDuration), where(file, field));
  return value;
}

std::vector<std::string> parse_resources(uint32_t file, const Field& field) {
  if (field.text == "-") return {};
  std::vector<std::string> resources;
  size_t start = 0;
  while (start <= field.text.size()) {
    size_t comma = std::min(field.text.find(',', start), field.text.size());
    std::string_view name = field.text.substr(start, comma - start);
    if (name.empty())
      throw Error(fmt::format("expected a resource name before ',' or at the end of '{}'", field.text),
                  SourceManager::global().locate(file, field.offset + start));
    resources.emplace_back(name);
    start = comma + 1;
  }
  return resources;
}

// Replaces "$N" (N >= 1) by argument N of the action.
std::string substitute_arguments(const std::string& pattern, const Action& action, SourceLoc loc) {
  std::string out;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '$' || i + 1 >= pattern.size() ||
        std::isdigit(static_cast<unsigned char>(pattern[i + 1])) == 0) {
      out += pattern[i];
      continue;
    }
    size_t number = 0;
    while (i + 1 < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[i + 1])) != 0)
      number = number * 10 + static_cast<size_t>(pattern[++i] - '0');
    if (number == 0 || number > action.args.size())
      throw Error(fmt::format("resource '{}' refers to argument {}, but {} has {} argument(s)",
                              pattern, number, action_text(action), action.args.size()),
                  loc);
    out += action.args[number - 1];
  }
  return out;
}

}  // namespace

std::string operator_key(std::string_view name) {
  while (!name.empty() && name.front() == '!') name.remove_prefix(1);
  std::string key;
  for (char c : name) key += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return key;
}

ResourceMap ResourceMap::parse(uint32_t file) {
  ResourceMap map;
  for (const auto& fields : table_lines(SourceManager::global().file(file).text)) {
    if (fields.size() < 2 || fields.size() > 3)
      throw Error(fmt::format("expected 'operator resources [duration]' (2 or 3 fields), found {} "
                              "field(s)",
                              fields.size()),
                  where(file, fields.front()));
    std::string key = operator_key(fields[0].text);
    if (key.empty())
      throw Error(fmt::format("expected an operator name, found '{}'", fields[0].text),
                  where(file, fields[0]));
    auto [it, inserted] =
        map.entries_.emplace(key, Entry{parse_resources(file, fields[1]), where(file, fields[0])});
    if (!inserted)
      throw Error(fmt::format("operator '{}' is already mapped at {}", fields[0].text,
                              SourceManager::global().describe(it->second.loc)),
                  where(file, fields[0]));
    if (fields.size() == 3)
      map.durations_[key] = parse_duration(file, fields[2]);
  }
  return map;
}

ResourceMap ResourceMap::load(const std::string& path) {
  return parse(SourceManager::global().load(path));
}

void ResourceMap::parse_durations(uint32_t file) {
  std::set<std::string> seen;
  for (const auto& fields : table_lines(SourceManager::global().file(file).text)) {
    if (fields.size() != 2)
      throw Error(fmt::format("expected 'operator duration' (2 fields), found {} field(s)",
                              fields.size()),
                  where(file, fields.front()));
    std::string key = operator_key(fields[0].text);
    if (key.empty() || !seen.insert(key).second)
      throw Error(fmt::format("expected an operator not given before, found '{}'", fields[0].text),
                  where(file, fields[0]));
    durations_[key] = parse_duration(file, fields[1]);
  }
}

void ResourceMap::load_durations(const std::string& path) {
  parse_durations(SourceManager::global().load(path));
}

bool ResourceMap::knows(const Action& action) const {
  return entries_.find(operator_key(action.name)) != entries_.end();
}

std::vector<std::string> ResourceMap::resources_of(const Action& action) const {
  auto it = entries_.find(operator_key(action.name));
  if (it == entries_.end()) return {};
  std::vector<std::string> resources;
  for (const auto& pattern : it->second.resources) {
    std::string resource = substitute_arguments(pattern, action, it->second.loc);
    if (std::find(resources.begin(), resources.end(), resource) == resources.end())
      resources.push_back(std::move(resource));
  }
  return resources;
}

int64_t ResourceMap::duration_of(const Action& action) const {
  auto it = durations_.find(operator_key(action.name));
  return it == durations_.end() ? 1 : it->second;
}

}  // namespace sc::plan
