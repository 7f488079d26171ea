#include "cli/output_file.hpp"

#include <fmt/format.h>

#include <fstream>

#include "support/diagnostic.hpp"

namespace sc::cli {

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw Error(fmt::format("{}: cannot write file", path));
}

}  // namespace sc::cli
