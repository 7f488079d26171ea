#include "shop/loader/include_search.hpp"

#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "parsers/lisp_reader.hpp"

namespace sc::shop::loader {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool same_name(Value a, Value b) {
  return a.is_symbol() && b.is_symbol() && lower(lisp::symbol_name(a)) == lower(lisp::symbol_name(b));
}

std::string find_file(const std::string& path, const std::string& dir, SourceLoc loc) {
  fs::path p(path);
  if (p.is_absolute() && fs::exists(p)) return p.string();
  if (!p.is_absolute() && fs::exists(fs::path(dir) / p)) return (fs::path(dir) / p).string();
  if (const char* env = std::getenv("SHOPCHIMP_INCLUDE_PATH")) {
    std::string list = env;
    size_t start = 0;
    while (start <= list.size()) {
      size_t end = list.find(':', start);
      if (end == std::string::npos) end = list.size();
      std::string d = list.substr(start, end - start);
      if (!d.empty() && fs::exists(fs::path(d) / p.filename())) return (fs::path(d) / p.filename()).string();
      start = end + 1;
    }
  }
  fail(loc, fmt::format("no such include file: {} (searched beside the including file and in SHOPCHIMP_INCLUDE_PATH)", path));
}

}  // namespace

std::vector<Elem> include_items(Value name, Value path, SourceLoc loc, const std::string& including_dir) {
  std::string file;
  if (path.is_nil()) file = lower(lisp::symbol_name(name)) + ".lisp";
  else if (path.is_string()) file = lisp::as_string(path);
  else fail(loc, fmt::format("expected the include pathname as a string but found {}", lisp::brief(path)));
  const std::string found = find_file(file, including_dir, loc);
  for (const auto& f : parsers::read_lisp_file(found)) {
    Value form = f.value;
    if (!form.is_cons()) continue;
    Value head = lisp::car(form);
    if (is_symbol_named(head, "DEFINE")) {
      Value spec = second(form);
      if (spec.is_cons() && is_symbol_named(lisp::car(spec), "DOMAIN") && same_name(second(spec), name))
        return elements(lisp::cdr(lisp::cdr(form)), f.loc, "the included PDDL domain");
    } else if (is_symbol_named(head, "DEFDOMAIN")) {
      Value spec = second(form);
      Value dname = spec.is_cons() ? lisp::car(spec) : spec;
      if (same_name(dname, name)) return elements(third(form), f.loc, "the included domain items");
    }
  }
  fail(loc, fmt::format("did not find the definition of domain {} in {}", lisp::symbol_name(name), found));
}

}  // namespace sc::shop::loader
