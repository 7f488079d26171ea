#pragma once
// Source files and positions. Every datum a reader produces carries a SourceLoc so that
// diagnostics can name file, line and column (1-based, columns count bytes).
#include <cstdint>
#include <memory>
#include <mutex>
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

// Owns the text of every file read in a run, or in a context (lisp/context.hpp owns one
// each); files are never unloaded (except by a SourceScope, which fuzz inputs use), so
// string_views into them stay valid for the manager's life. Threads may load and read at once
// (two threads in one context): every call takes a lock, and a file, once added, never moves.
// A SourceLoc's file id means something only in the manager that made it.
class SourceManager {
 public:
  SourceManager();
  // Reads a file; throws sc::Error (no location) if it cannot be read.
  uint32_t load(const std::string& path);
  // Registers text that does not come from disk (tests, generated input).
  uint32_t add(std::string path, std::string text);
  [[nodiscard]] const SourceFile& file(uint32_t id) const;
  // "path:line:col" (or just "path", or "" when unknown).
  [[nodiscard]] std::string describe(SourceLoc loc) const;
  // Computes the line/column of a byte offset in a file.
  [[nodiscard]] SourceLoc locate(uint32_t file, size_t offset) const;
  // Number of ids handed out so far (id 0 included).
  [[nodiscard]] uint32_t size() const;
  // Forgets every file with an id >= count; their ids are handed out again.
  void truncate(uint32_t count);

  // The calling thread's manager: the innermost SourceManagerScope's (a lisp::ContextScope
  // sets one), else the process's default manager (the CLI's).
  static SourceManager& global();

 private:
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<SourceFile>> files_;
  std::vector<std::vector<uint32_t>> line_starts_;
};

// Makes `sources` the calling thread's SourceManager::global() until the scope ends.
class SourceManagerScope {
 public:
  explicit SourceManagerScope(SourceManager& sources);
  ~SourceManagerScope();
  SourceManagerScope(const SourceManagerScope&) = delete;
  SourceManagerScope& operator=(const SourceManagerScope&) = delete;

 private:
  SourceManager* previous_;
};

// Registrations that end with the scope: every file added to `sources` while it lives is
// forgotten when it ends, so a process that reads many short-lived texts (a fuzz target, one
// input after another) does not keep them all. Nothing may keep a location, error or
// string_view into those files past the scope; the CLI never opens one.
class SourceScope {
 public:
  explicit SourceScope(SourceManager& sources = SourceManager::global()) : sources_(sources), mark_(sources.size()) {}
  ~SourceScope() { sources_.truncate(mark_); }
  SourceScope(const SourceScope&) = delete;
  SourceScope& operator=(const SourceScope&) = delete;

 private:
  SourceManager& sources_;
  uint32_t mark_;
};

}  // namespace sc
