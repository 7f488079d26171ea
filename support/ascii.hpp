#pragma once
// ASCII case folding for names: SHOP prints symbols upper-case, while models, CHIMP files and
// command lines may write them in any case.
#include <cctype>
#include <string>

namespace sc {

inline std::string ascii_upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace sc
