#pragma once
// Writing the files a run produces (plans, Gantt charts, trees, translations, campaign
// tables and reports). A regular file is written under a temporary name in its own
// directory and renamed over the target only once it is complete, so an interrupted or
// failed run leaves the old file (or none), never a truncated one. Devices and pipes
// (/dev/null, /dev/stdout, a FIFO) are written in place: there is nothing to rename.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sc {

// Throws sc::Error "PATH: cannot write: REASON" when the file cannot be written completely.
void write_file(const std::string& path, std::string_view text);

// Files that belong together (translate's OUT.ddl and OUT.pdl): every one is written under
// its temporary name first, and only when all are complete are they renamed, so a failure
// leaves none of them changed.
void write_files(const std::vector<std::pair<std::string, std::string_view>>& files);

}  // namespace sc
