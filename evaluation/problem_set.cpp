#include "evaluation/problem_set.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <filesystem>
#include <map>

#include "support/diagnostic.hpp"

namespace sc::evaluation {

namespace {

struct Field {
  std::string text;
  size_t offset = 0;
};

// Blank-separated fields of one line, comment stripped.
std::vector<Field> fields_of(std::string_view line, size_t line_offset) {
  std::vector<Field> out;
  size_t i = 0;
  while (i < line.size() && line[i] != '#') {
    if (std::isspace(static_cast<unsigned char>(line[i])) != 0) {
      ++i;
      continue;
    }
    size_t start = i;
    while (i < line.size() && line[i] != '#' && std::isspace(static_cast<unsigned char>(line[i])) == 0) ++i;
    out.push_back({std::string(line.substr(start, i - start)), line_offset + start});
  }
  return out;
}

// `text` resolved against the manifest's folder; sc::Error at `loc` unless it is a file.
std::string existing_file(const std::filesystem::path& folder, const std::string& text, const std::string& what,
                          SourceLoc loc) {
  std::filesystem::path path(text);
  if (path.is_relative()) path = folder / path;
  std::string resolved = path.lexically_normal().string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(fmt::format("expected {} but '{}' is not a readable file", what, resolved), loc);
  return resolved;
}

}  // namespace

std::vector<ManifestLine> read_manifest(uint32_t file) {
  const SourceManager& sources = SourceManager::global();
  const SourceFile& source = sources.file(file);
  const std::filesystem::path folder = std::filesystem::path(source.path).parent_path();
  std::vector<ManifestLine> out;
  std::string_view text = source.text;
  size_t offset = 0;
  while (offset < text.size()) {
    size_t end = text.find('\n', offset);
    if (end == std::string_view::npos) end = text.size();
    std::vector<Field> fields = fields_of(text.substr(offset, end - offset), offset);
    offset = end + 1;
    if (fields.empty()) continue;
    ManifestLine line;
    line.file_loc = sources.locate(file, fields[0].offset);
    line.file = existing_file(folder, fields[0].text, "a SHOP problem file", line.file_loc);
    std::map<std::string, SourceLoc> seen;
    for (size_t i = 1; i < fields.size(); ++i) {
      SourceLoc loc = sources.locate(file, fields[i].offset);
      if (size_t eq = fields[i].text.find('='); eq != std::string::npos) {
        std::string key = fields[i].text.substr(0, eq);
        std::string* target = key == "chimp-domain" ? &line.chimp_domain : key == "chimp-problem" ? &line.chimp_problem : nullptr;
        if (target == nullptr)
          throw Error(fmt::format("expected chimp-domain=FILE or chimp-problem=FILE but found '{}'", fields[i].text), loc);
        SourceLoc value_loc = sources.locate(file, fields[i].offset + eq + 1);
        *target = existing_file(folder, fields[i].text.substr(eq + 1), "a CHIMP " + key.substr(6) + " file", value_loc);
        continue;
      }
      std::string key = fields[i].text;
      for (char& c : key) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      if (auto [it, fresh] = seen.emplace(key, loc); !fresh)
        throw Error(fmt::format("problem {} is listed twice on this line (first at column {})", fields[i].text,
                                it->second.column),
                    loc);
      line.names.push_back(fields[i].text);
      line.name_locs.push_back(loc);
    }
    if (line.chimp_domain.empty() != line.chimp_problem.empty())
      throw Error("expected both chimp-domain=FILE and chimp-problem=FILE, or neither", line.file_loc);
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<ManifestLine> load_manifest(const std::string& path) {
  return read_manifest(SourceManager::global().load(path));
}

void check_unique_names(const std::vector<ProblemEntry>& entries) {
  // Keyed by file stem: two names with one stem would share a plan folder.
  std::map<std::string, const ProblemEntry*> seen;
  for (const auto& entry : entries) {
    auto [it, fresh] = seen.emplace(file_stem(entry.name), &entry);
    if (fresh) continue;
    std::string first = SourceManager::global().describe(it->second->loc);
    throw Error(fmt::format("problem {} is planned twice in this campaign{}", entry.name,
                            first.empty() ? std::string() : " (first at " + first + ")"),
                entry.loc);
  }
}

Shard parse_shard(const std::string& text) {
  Shard shard;
  size_t slash = text.find('/');
  auto number = [](std::string_view digits, size_t& value) {
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return ec == std::errc() && end == digits.data() + digits.size() && !digits.empty();
  };
  std::string_view all = text;
  if (slash == std::string::npos || !number(all.substr(0, slash), shard.index) ||
      !number(all.substr(slash + 1), shard.count) || shard.count == 0 || shard.index == 0 ||
      shard.index > shard.count)
    throw Error(fmt::format("--shard: expected I/N with 1 <= I <= N (e.g. 2/4) but found '{}'", text));
  return shard;
}

bool in_shard(size_t position, const Shard& shard) { return position % shard.count == shard.index - 1; }

std::string file_stem(const std::string& name) {
  std::string out;
  for (char c : name)
    out += (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '-' || c == '+') ? c : '_';
  return out.empty() ? "_" : out;
}

}  // namespace sc::evaluation
