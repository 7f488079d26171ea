#include "support/source.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "support/diagnostic.hpp"

namespace sc {

namespace {
// The largest domain or problem known, an IPC Minecraft problem, is 5.4 MiB; /dev/zero or a
// runaway pipe must not fill memory.
constexpr size_t kMaxFileBytes = size_t{64} << 20;
}  // namespace

SourceManager::SourceManager() {
  files_.push_back(std::make_unique<SourceFile>());  // id 0: "no file"
  line_starts_.emplace_back();
}

uint32_t SourceManager::load(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(fmt::format("{}: is a directory, expected a file", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open file", path));
  // Read in blocks up to kMaxFileBytes, so that /dev/zero or a runaway pipe is an error
  // instead of filling memory.
  // The block is not zeroed: a zeroed 1 MiB block cost each load about 2 ms of memset and
  // page faults, more than reading and parsing a small HDDL file; only what is read is touched.
  // A regular file smaller than the block is read with a block one byte larger than it (the
  // second read finds the end), which spares a small file the 1 MiB block's mmap and munmap.
  size_t block_size = size_t{1} << 20;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size < block_size) block_size = static_cast<size_t>(size) + 1;
  std::string text;
  auto block = std::make_unique_for_overwrite<char[]>(block_size);
  while (in.read(block.get(), static_cast<std::streamsize>(block_size)) || in.gcount() > 0) {
    text.append(block.get(), static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes)
      throw Error(fmt::format("{}: larger than {} MiB, the most an input file may hold", path, kMaxFileBytes >> 20));
  }
  if (in.bad()) throw Error(fmt::format("{}: cannot read file", path));
  return add(path, std::move(text));
}

uint32_t SourceManager::add(std::string path, std::string text) {
  std::vector<uint32_t> starts{0};
  for (const char* p = text.data(), *end = p + text.size(); (p = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)))) != nullptr;)
    starts.push_back(static_cast<uint32_t>(++p - text.data()));
  auto file = std::make_unique<SourceFile>(SourceFile{std::move(path), std::move(text)});
  const std::lock_guard<std::mutex> lock(mutex_);
  files_.push_back(std::move(file));
  line_starts_.push_back(std::move(starts));
  return static_cast<uint32_t>(files_.size() - 1);
}

const SourceFile& SourceManager::file(uint32_t id) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return *files_.at(id);
}

uint32_t SourceManager::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<uint32_t>(files_.size());
}

void SourceManager::truncate(uint32_t count) {
  const std::lock_guard<std::mutex> lock(mutex_);
  // Id 0 ("no file") always stays.
  count = std::max<uint32_t>(count, 1);
  if (count >= files_.size()) return;
  files_.resize(count);
  line_starts_.resize(count);
}

SourceLoc SourceManager::locate(uint32_t file, size_t offset) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto& starts = line_starts_.at(file);
  auto it = std::upper_bound(starts.begin(), starts.end(), static_cast<uint32_t>(offset));
  auto line = static_cast<uint32_t>(it - starts.begin());
  return SourceLoc{file, line, static_cast<uint32_t>(offset - starts[line - 1] + 1)};
}

std::string SourceManager::describe(SourceLoc loc) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (loc.file == 0 || loc.file >= files_.size()) return {};
  const auto& path = files_[loc.file]->path;
  if (!loc.known()) return path;
  return fmt::format("{}:{}:{}", path, loc.line, loc.column);
}

namespace {
thread_local SourceManager* t_sources = nullptr;  // the innermost SourceManagerScope's manager
}  // namespace

SourceManager& SourceManager::global() {
  if (t_sources != nullptr) return *t_sources;
  static SourceManager manager;
  return manager;
}

SourceManagerScope::SourceManagerScope(SourceManager& sources) : previous_(t_sources) { t_sources = &sources; }
SourceManagerScope::~SourceManagerScope() { t_sources = previous_; }

}  // namespace sc
