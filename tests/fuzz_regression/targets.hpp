#pragma once
// The fuzz targets as the tests see them: a folder name under fuzz/regression/ and
// fuzz/seeds/, and its entry (fuzz/CMakeLists.txt builds fuzz_NAME around NAME_input).
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz/inputs.hpp"

namespace fuzz_tests {

using Entry = void (*)(std::string_view);

inline const std::map<std::string, Entry>& targets() {
  static const std::map<std::string, Entry> kTargets{
      {"shop_loader", sc::fuzz::shop_loader_input},
      {"chimp_reader", sc::fuzz::chimp_reader_input},
      {"plan_reader", sc::fuzz::plan_reader_input},
      {"execution_model", sc::fuzz::execution_model_input},
      {"lisp_eval", sc::fuzz::lisp_eval_input},
  };
  return kTargets;
}

inline const std::filesystem::path kFuzzDir = std::filesystem::path(SHOPCHIMP_SOURCE_DIR) / "fuzz";

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace fuzz_tests
