#pragma once
// The problems of a campaign: which SHOP files to load for each and which problem to plan,
// from the command line (`--problem P...` / `--all-problems`) or from a manifest file, and
// the shard of them one run plans.
//
// Manifest format (text, one problem file a line, '#' to the end of a line is a comment):
//   PROBLEM-FILE [PROBLEM-NAME...] [chimp-domain=DDL chimp-problem=PDL]
// PROBLEM-FILE is relative to the manifest's folder (or absolute) and is loaded after the
// campaign's SHOP files; without names, every problem it defines is planned, in definition
// order. The optional pair names a hand-written CHIMP domain and problem for the line's
// problems (the `chimp` pipeline), relative like PROBLEM-FILE. Fields are separated by blanks.
#include <cstddef>
#include <string>
#include <vector>

#include "support/source.hpp"

namespace sc::evaluation {

struct ProblemEntry {
  std::string name;                // as printed by the loader, e.g. SERVE-COFFEE-1: the row key
  std::vector<std::string> files;  // SHOP files to load, in order
  SourceLoc loc;                   // manifest field naming it (unknown for the command line)
  std::string chimp_domain;        // hand-written CHIMP input, both or neither
  std::string chimp_problem;
};

// A manifest line before its problems are known.
struct ManifestLine {
  std::string file;                // resolved path
  SourceLoc file_loc;
  std::vector<std::string> names;  // empty = every problem of the file
  std::vector<SourceLoc> name_locs;
  std::string chimp_domain;  // resolved paths, both or neither
  std::string chimp_problem;
};

// Reads a manifest registered in SourceManager::global(). sc::Error "file:line:col: ..." for a
// file that does not exist, a line listing one name twice, an unknown KEY=VALUE field, or
// only one of chimp-domain / chimp-problem.
std::vector<ManifestLine> read_manifest(uint32_t file);
std::vector<ManifestLine> load_manifest(const std::string& path);

// sc::Error at the second entry when two entries have the same name (their rows would mix).
void check_unique_names(const std::vector<ProblemEntry>& entries);

// "I/N" with 1 <= I <= N: run I of N plans entries I-1, I-1+N, I-1+2N, ...
struct Shard {
  size_t index = 1;
  size_t count = 1;
};
// sc::Error naming the expected form for anything else.
Shard parse_shard(const std::string& text);
[[nodiscard]] bool in_shard(size_t position, const Shard& shard);

// The name as a file name: letters, digits, '.', '_', '-' and '+' kept, everything else '_'.
std::string file_stem(const std::string& name);

}  // namespace sc::evaluation
