#pragma once
// The Common Lisp reader, for the subset of reader syntax SHOP files use: symbols with the
// standard case rules (unescaped characters upcase, |...| and \x keep case, package
// prefixes dropped, keywords keep ':'), integers, ratios, floats with CL exponent markers
// (e/s/f = single-float, d/l = double-float), strings, quote, backquote/unquote, #'f,
// #.form (read-time evaluation, through a hook), #+/#- feature expressions, #| |# and ;
// comments. Every list cell records where its element was read (lisp::Cons::car_loc).
#include <functional>
#include <string>
#include <vector>

#include "lisp/value.hpp"
#include "support/source.hpp"

namespace sc::parsers {

struct LispForm {
  lisp::Value value;
  SourceLoc loc;
};

struct LispReaderOptions {
  // Called for #.form; the default (empty) makes #. an error.
  std::function<lisp::Value(lisp::Value form, SourceLoc loc)> read_eval;
};

// Reads every top-level form of a loaded file (id from SourceManager::global()).
std::vector<LispForm> read_lisp_forms(uint32_t file, const LispReaderOptions& options = {});
// Convenience: registers `text` under `name` and reads it.
std::vector<LispForm> read_lisp_string(const std::string& name, const std::string& text,
                                       const LispReaderOptions& options = {});
// Loads and reads a file from disk.
std::vector<LispForm> read_lisp_file(const std::string& path, const LispReaderOptions& options = {});

}  // namespace sc::parsers
