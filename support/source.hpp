#pragma once
// Source files and positions. Every datum a reader produces carries a SourceLoc so that
// diagnostics can name file, line and column (1-based, columns count bytes).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sc {

struct SourceLoc {
  uint32_t file = 0;  // index into SourceManager; 0 = no file
  uint32_t line = 0;  // 1-based; 0 = unknown
  uint32_t column = 0;
  [[nodiscard]] bool known() const { return line != 0; }
};

struct SourceFile {
  std::string path;  // as given by the user
  std::string text;
};

// Owns the text of every file read in a run; files are never unloaded, so string_views
// into them stay valid for the whole run.
class SourceManager {
 public:
  SourceManager();
  // Reads a file; throws sc::Error (no location) if it cannot be read.
  uint32_t load(const std::string& path);
  // Registers text that does not come from disk (tests, generated input).
  uint32_t add(std::string path, std::string text);
  [[nodiscard]] const SourceFile& file(uint32_t id) const { return *files_.at(id); }
  // "path:line:col" (or just "path", or "" when unknown).
  [[nodiscard]] std::string describe(SourceLoc loc) const;
  // Computes the line/column of a byte offset in a file.
  [[nodiscard]] SourceLoc locate(uint32_t file, size_t offset) const;

  static SourceManager& global();

 private:
  std::vector<std::unique_ptr<SourceFile>> files_;
  std::vector<std::vector<uint32_t>> line_starts_;
};

}  // namespace sc
