#pragma once
// Writing the files subcommands produce (Gantt charts, trees, translations).
#include <string>

namespace sc::cli {

// Writes `text` to `path`; throws sc::Error naming the path when it cannot be opened or
// written completely.
void write_file(const std::string& path, const std::string& text);

}  // namespace sc::cli
