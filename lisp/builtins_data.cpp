// Equality, type predicates, symbols and strings, hash tables, arrays, EVAL, ERROR and
// the few pathname functions SHOP files use at read time (#.(merge-pathnames ...)).
#include "lisp/compiler.hpp"
#include "lisp/format.hpp"
#include "lisp/numbers.hpp"
#include "lisp/printer.hpp"
#include "lisp/sequences.hpp"

namespace sc::lisp {

namespace {

using Args = std::span<const Value>;

Value eq_fn(State&, Args a, SourceLoc) { return boolean(a[0] == a[1]); }
Value eql_fn(State&, Args a, SourceLoc) { return boolean(eql(a[0], a[1])); }
Value equal_fn(State&, Args a, SourceLoc) { return boolean(equal(a[0], a[1])); }
Value equalp_fn(State&, Args a, SourceLoc) { return boolean(equalp(a[0], a[1])); }

Value symbolp(State&, Args a, SourceLoc) { return boolean(a[0].is_symbol()); }
Value keywordp(State&, Args a, SourceLoc) { return boolean(a[0].is_symbol() && symbol_info(a[0]).keyword); }
Value stringp(State&, Args a, SourceLoc) { return boolean(a[0].is_string()); }
Value functionp(State&, Args a, SourceLoc) { return boolean(a[0].is_kind(Kind::Function)); }
Value hash_table_p(State&, Args a, SourceLoc) { return boolean(a[0].is_kind(Kind::HashTable)); }
Value arrayp(State&, Args a, SourceLoc) { return boolean(a[0].is_kind(Kind::Vector) || a[0].is_string()); }

const std::string& string_arg(Value v, SourceLoc loc) {
  if (v.is_string()) return as_string(v);
  if (v.is_symbol()) return symbol_name(v);
  type_error(v, "STRING", loc);
}

Value symbol_name_fn(State&, Args a, SourceLoc loc) {
  if (!a[0].is_symbol()) type_error(a[0], "SYMBOL", loc);
  const std::string& name = symbol_name(a[0]);
  bool keyword = symbol_info(a[0]).keyword;
  return Heap::global().string(keyword ? name.substr(1) : name);
}
// INTERN keeps the exact name (no case conversion); the KEYWORD package makes keywords.
Value intern_fn(State&, Args a, SourceLoc loc) {
  if (!a[0].is_string()) type_error(a[0], "STRING", loc);
  bool keyword = a.size() > 1 && (a[1] == sym(":KEYWORD") || a[1] == sym("KEYWORD") ||
                                  (a[1].is_string() && as_string(a[1]) == "KEYWORD"));
  return sym(keyword ? ":" + as_string(a[0]) : as_string(a[0]));
}
Value make_symbol(State&, Args a, SourceLoc loc) {
  if (!a[0].is_string()) type_error(a[0], "STRING", loc);
  return Value::symbol(SymbolTable::global().gensym(as_string(a[0]) + "#"));
}
Value gensym_fn(State&, Args a, SourceLoc) {
  std::string prefix = !a.empty() && a[0].is_string() ? as_string(a[0]) : "G";
  return Value::symbol(SymbolTable::global().gensym(prefix));
}
Value string_fn(State&, Args a, SourceLoc loc) { return a[0].is_string() ? a[0] : Heap::global().string(string_arg(a[0], loc)); }
template <int (*conv)(int)>
Value string_case(State&, Args a, SourceLoc loc) {
  std::string s = string_arg(a[0], loc);
  for (char& ch : s) ch = static_cast<char>(conv(static_cast<unsigned char>(ch)));
  return Heap::global().string(std::move(s));
}
Value string_eq(State&, Args a, SourceLoc loc) { return boolean(string_arg(a[0], loc) == string_arg(a[1], loc)); }
Value string_equal(State&, Args a, SourceLoc loc) {
  Value x = Heap::global().string(string_arg(a[0], loc)), y = Heap::global().string(string_arg(a[1], loc));
  return boolean(equalp(x, y));
}
Value string_lt(State&, Args a, SourceLoc loc) { return boolean(string_arg(a[0], loc) < string_arg(a[1], loc)); }
Value string_gt(State&, Args a, SourceLoc loc) { return boolean(string_arg(a[0], loc) > string_arg(a[1], loc)); }

Value concatenate_fn(State&, Args a, SourceLoc loc) {
  Value type = a[0];
  if (type == sym("STRING") || type == sym("SIMPLE-STRING")) {
    std::string out;
    for (size_t i = 1; i < a.size(); ++i) {
      if (a[i].is_string()) out += as_string(a[i]);
      else if (!a[i].is_nil()) type_error(a[i], "STRING", loc);
    }
    return Heap::global().string(std::move(out));
  }
  std::vector<Value> items;
  for (size_t i = 1; i < a.size(); ++i)
    for (Value v : sequence_items(a[i], loc)) items.push_back(v);
  if (type == sym("LIST")) return list_from(items);
  if (type == sym("VECTOR") || type == sym("SIMPLE-VECTOR")) return Heap::global().vector(items);
  throw Error(fmt::format("unsupported result type {} for CONCATENATE", print(type)), loc);
}

// ------------------------------------------------------------------ hash tables
HashTable& table_arg(Value v, SourceLoc loc) {
  if (!v.is_kind(Kind::HashTable)) type_error(v, "HASH-TABLE", loc);
  return as_hash_table(v);
}
Value make_hash_table(State&, Args a, SourceLoc loc) {
  HashTable::Test test = HashTable::Test::Eql;
  if (a.size() % 2 != 0) throw Error("odd number of keyword arguments to MAKE-HASH-TABLE", loc);
  for (size_t i = 0; i < a.size(); i += 2) {
    if (a[i] == sym(":TEST")) {
      Value t = a[i + 1];
      SymbolId name = t.is_symbol() ? t.as_symbol() : t.is_kind(Kind::Function) ? as_function(t).name : 0;
      const std::string& n = SymbolTable::global().name(name);
      if (n == "EQ") test = HashTable::Test::Eq;
      else if (n == "EQL") test = HashTable::Test::Eql;
      else if (n == "EQUAL") test = HashTable::Test::Equal;
      else if (n == "EQUALP") test = HashTable::Test::Equalp;
      else throw Error(fmt::format("unsupported hash table test {}", print(t)), loc);
    } else if (a[i] != sym(":SIZE") && a[i] != sym(":REHASH-SIZE") && a[i] != sym(":REHASH-THRESHOLD")) {
      throw Error(fmt::format("unsupported keyword argument {} to MAKE-HASH-TABLE", print(a[i])), loc);
    }
  }
  return Heap::global().hash_table(test);
}
Value gethash_fn(State&, Args a, SourceLoc loc) {
  const Value* v = table_arg(a[1], loc).find(a[0]);
  return v ? *v : (a.size() > 2 ? a[2] : NIL);
}
Value remhash_fn(State&, Args a, SourceLoc loc) { return boolean(table_arg(a[1], loc).remove(a[0])); }
Value clrhash_fn(State&, Args a, SourceLoc loc) {
  table_arg(a[0], loc).clear();
  return a[0];
}
Value hash_table_count(State&, Args a, SourceLoc loc) {
  return Value::fixnum(static_cast<int64_t>(table_arg(a[0], loc).count));
}
Value maphash_fn(State& st, Args a, SourceLoc loc) {
  HashTable& h = table_arg(a[1], loc);
  // Entries added during the walk are not visited (CL leaves that undefined).
  size_t n = h.entries.size();
  for (size_t i = 0; i < n; ++i) {
    if (!h.entries[i].live) continue;
    Value pair[2] = {h.entries[i].key, h.entries[i].value};
    st.funcall(a[0], pair, loc);
  }
  return NIL;
}

// ------------------------------------------------------------------ arrays
Value make_array(State&, Args a, SourceLoc loc) {
  std::vector<size_t> dims;
  auto dim = [&](Value d) {
    if (!d.is_fixnum() || d.as_fixnum() < 0) type_error(d, "(INTEGER 0)", loc);
    dims.push_back(static_cast<size_t>(d.as_fixnum()));
  };
  if (a[0].is_list()) for (Value d : ListRange(a[0])) dim(d);
  else dim(a[0]);
  Value initial = NIL, contents = kUnbound;
  if ((a.size() - 1) % 2 != 0) throw Error("odd number of keyword arguments to MAKE-ARRAY", loc);
  for (size_t i = 1; i + 1 < a.size(); i += 2) {
    if (a[i] == sym(":INITIAL-ELEMENT")) initial = a[i + 1];
    else if (a[i] == sym(":INITIAL-CONTENTS")) contents = a[i + 1];
    else if (a[i] != sym(":ELEMENT-TYPE"))
      throw Error(fmt::format("unsupported keyword argument {} to MAKE-ARRAY", print(a[i])), loc);
  }
  size_t total = 1;
  for (size_t d : dims) total *= d;
  std::vector<Value> items(total, initial);
  if (contents != kUnbound) {
    // Flatten nested initial contents row-major.
    std::vector<Value> flat;
    std::function<void(Value, size_t)> walk = [&](Value c, size_t axis) {
      if (axis == dims.size()) {
        flat.push_back(c);
        return;
      }
      for (Value x : sequence_items(c, loc)) walk(x, axis + 1);
    };
    walk(contents, 0);
    if (flat.size() != total) throw Error("MAKE-ARRAY :INITIAL-CONTENTS does not match the dimensions", loc);
    items = std::move(flat);
  }
  Value v = Heap::global().vector(std::move(items));
  if (dims.size() != 1) const_cast<Vector*>(static_cast<const Vector*>(v.as_object()))->dimensions = dims;
  return v;
}
Value aref_fn(State&, Args a, SourceLoc loc) { return array_element(a[0], a.subspan(1), loc); }
Value vector_fn(State&, Args a, SourceLoc) { return Heap::global().vector(std::vector<Value>(a.begin(), a.end())); }
Value array_dimensions(State&, Args a, SourceLoc loc) {
  if (!a[0].is_kind(Kind::Vector)) type_error(a[0], "ARRAY", loc);
  const Vector& v = *static_cast<const Vector*>(a[0].as_object());
  if (v.dimensions.empty()) return list({Value::fixnum(static_cast<int64_t>(v.items.size()))});
  std::vector<Value> dims;
  for (size_t d : v.dimensions) dims.push_back(Value::fixnum(static_cast<int64_t>(d)));
  return list_from(dims);
}
Value array_dimension(State& st, Args a, SourceLoc loc) {
  Value dims = array_dimensions(st, a.subspan(0, 1), loc);
  if (!a[1].is_fixnum() || a[1].as_fixnum() < 0 || static_cast<size_t>(a[1].as_fixnum()) >= length(dims))
    throw Error(fmt::format("invalid axis {}", print(a[1])), loc);
  return nth_elem(dims, static_cast<size_t>(a[1].as_fixnum()));
}

// ------------------------------------------------------------------ evaluation
Value eval_fn(State& st, Args a, SourceLoc loc) { return st.eval_datum(a[0], loc); }
Value values_fn(State&, Args a, SourceLoc) { return a.empty() ? NIL : a[0]; }
Value symbol_value(State& st, Args a, SourceLoc loc) {
  if (!a[0].is_symbol()) type_error(a[0], "SYMBOL", loc);
  return st.eval_datum(a[0], loc);
}
Value set_fn(State& st, Args a, SourceLoc loc) {
  if (!a[0].is_symbol()) type_error(a[0], "SYMBOL", loc);
  st.set_global_value(a[0].as_symbol(), a[1], loc);
  return a[1];
}
Value boundp(State& st, Args a, SourceLoc loc) {
  if (!a[0].is_symbol()) type_error(a[0], "SYMBOL", loc);
  SymbolId id = a[0].as_symbol();
  return boolean(st.bound_value(id) != kUnbound);
}
Value fboundp(State& st, Args a, SourceLoc loc) {
  if (!a[0].is_symbol()) type_error(a[0], "SYMBOL", loc);
  return boolean(st.find_cell(a[0].as_symbol()) != nullptr);
}
Value error_fn(State& st, Args a, SourceLoc loc) {
  if (a[0].is_string()) throw Error(format_string(st, as_string(a[0]), a.subspan(1), loc), loc);
  throw Error(fmt::format("error of type {} signalled", print(a[0])), loc);
}

bool typep(Value v, Value type, SourceLoc loc) {
  if (type == T) return true;
  if (!type.is_symbol()) throw Error(fmt::format("unsupported type specifier {}", print(type)), loc);
  const std::string& n = symbol_name(type);
  bool is_float = v.is_single() || v.is_kind(Kind::Double);
  if (n == "NUMBER" || n == "REAL") return v.is_number();
  if (n == "INTEGER") return is_integer(v);
  if (n == "FIXNUM") return v.is_fixnum() || (is_integer(v) && integer_value(v) >= -(int128{1} << 62) && integer_value(v) < (int128{1} << 62));
  if (n == "RATIO") return v.is_kind(Kind::Ratio);
  if (n == "RATIONAL") return is_integer(v) || v.is_kind(Kind::Ratio);
  if (n == "FLOAT") return is_float;
  if (n == "SINGLE-FLOAT" || n == "SHORT-FLOAT") return v.is_single();
  if (n == "DOUBLE-FLOAT" || n == "LONG-FLOAT") return v.is_kind(Kind::Double);
  if (n == "SYMBOL") return v.is_symbol();
  if (n == "KEYWORD") return v.is_symbol() && symbol_info(v).keyword;
  if (n == "STRING") return v.is_string();
  if (n == "LIST") return v.is_list();
  if (n == "CONS") return v.is_cons();
  if (n == "NULL") return v.is_nil();
  if (n == "ATOM") return !v.is_cons();
  if (n == "HASH-TABLE") return v.is_kind(Kind::HashTable);
  if (n == "ARRAY" || n == "VECTOR" || n == "SIMPLE-VECTOR") return v.is_kind(Kind::Vector);
  if (n == "FUNCTION") return v.is_kind(Kind::Function);
  if (n == "SEQUENCE") return v.is_list() || v.is_kind(Kind::Vector) || v.is_string();
  throw Error(fmt::format("unsupported type specifier {}", print(type)), loc);
}
Value typep_fn(State&, Args a, SourceLoc loc) { return boolean(typep(a[0], a[1], loc)); }

Value coerce_fn(State&, Args a, SourceLoc loc) {
  Value type = a[1];
  const std::string n = type.is_symbol() ? symbol_name(type) : "";
  if (n == "FLOAT") return num::to_float(a[0], nullptr, loc);
  if (n == "SINGLE-FLOAT" || n == "SHORT-FLOAT") return num::to_single(a[0], loc);
  if (n == "DOUBLE-FLOAT" || n == "LONG-FLOAT") return num::to_double(a[0], loc);
  if (n == "LIST") return list_from(sequence_items(a[0], loc));
  if (n == "VECTOR" || n == "SIMPLE-VECTOR") return Heap::global().vector(sequence_items(a[0], loc));
  if (n == "T") return a[0];
  if (typep(a[0], type, loc)) return a[0];
  throw Error(fmt::format("cannot coerce {} to {}", print(a[0]), print(type)), loc);
}

// Pathnames are plain strings in the subset.
Value merge_pathnames(State&, Args a, SourceLoc loc) {
  std::string name = string_arg(a[0], loc);
  if (a.size() < 2 || a[1].is_nil() || (!name.empty() && name[0] == '/')) return Heap::global().string(name);
  std::string base = string_arg(a[1], loc);
  auto slash = base.rfind('/');
  return Heap::global().string(slash == std::string::npos ? name : base.substr(0, slash + 1) + name);
}

}  // namespace

void register_data_builtins(State& st) {
  st.native("EQ", eq_fn, 2, 2);
  st.native("EQL", eql_fn, 2, 2);
  st.native("EQUAL", equal_fn, 2, 2);
  st.native("EQUALP", equalp_fn, 2, 2);
  st.native("SYMBOLP", symbolp, 1, 1);
  st.native("KEYWORDP", keywordp, 1, 1);
  st.native("STRINGP", stringp, 1, 1);
  st.native("FUNCTIONP", functionp, 1, 1);
  st.native("HASH-TABLE-P", hash_table_p, 1, 1);
  st.native("ARRAYP", arrayp, 1, 1);
  st.native("VECTORP", arrayp, 1, 1);
  st.native("SYMBOL-NAME", symbol_name_fn, 1, 1);
  st.native("INTERN", intern_fn, 1, 2);
  st.native("MAKE-SYMBOL", make_symbol, 1, 1);
  st.native("GENSYM", gensym_fn, 0, 1);
  st.native("STRING", string_fn, 1, 1);
  st.native("STRING-UPCASE", string_case<std::toupper>, 1, 1);
  st.native("STRING-DOWNCASE", string_case<std::tolower>, 1, 1);
  st.native("STRING=", string_eq, 2, 2);
  st.native("STRING-EQUAL", string_equal, 2, 2);
  st.native("STRING<", string_lt, 2, 2);
  st.native("STRING>", string_gt, 2, 2);
  st.native("CONCATENATE", concatenate_fn, 1);
  st.native("MAKE-HASH-TABLE", make_hash_table, 0);
  st.native("GETHASH", gethash_fn, 2, 3);
  st.native("REMHASH", remhash_fn, 2, 2);
  st.native("CLRHASH", clrhash_fn, 1, 1);
  st.native("HASH-TABLE-COUNT", hash_table_count, 1, 1);
  st.native("MAPHASH", maphash_fn, 2, 2);
  st.native("MAKE-ARRAY", make_array, 1);
  st.native("AREF", aref_fn, 1);
  st.native("SVREF", aref_fn, 2, 2);
  st.native("VECTOR", vector_fn, 0);
  st.native("ARRAY-DIMENSIONS", array_dimensions, 1, 1);
  st.native("ARRAY-DIMENSION", array_dimension, 2, 2);
  st.native("EVAL", eval_fn, 1, 1);
  st.native("VALUES", values_fn, 0);
  st.native("SYMBOL-VALUE", symbol_value, 1, 1);
  st.native("SET", set_fn, 2, 2);
  st.native("BOUNDP", boundp, 1, 1);
  st.native("FBOUNDP", fboundp, 1, 1);
  st.native("ERROR", error_fn, 1);
  st.native("TYPEP", typep_fn, 2, 2);
  st.native("COERCE", coerce_fn, 2, 2);
  st.native("MERGE-PATHNAMES", merge_pathnames, 1, 3);
}

}  // namespace sc::lisp
