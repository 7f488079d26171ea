// FORMAT and the printing functions (PRINT, PRIN1, PRINC, TERPRI, ...).
#include "lisp/format.hpp"

#include <iostream>

#include "lisp/numbers.hpp"
#include "lisp/printer.hpp"

namespace sc::lisp {

namespace {

using Args = std::span<const Value>;

struct Directive {
  std::vector<std::optional<int64_t>> params;
  bool colon = false;
  bool at = false;
  char op = 0;
};

class Formatter {
 public:
  static constexpr int64_t kMaxParameter = 1000000;

  Formatter(State& st, const std::string& control, SourceLoc loc) : st_(st), control_(control), loc_(loc) {}

  // Formats control_[begin, end) consuming args; returns false when ~^ stopped it.
  bool run(size_t begin, size_t end, Args args, size_t& next, std::string& out) {
    for (size_t i = begin; i < end;) {
      char ch = control_[i];
      if (ch != '~') {
        out += ch;
        ++i;
        continue;
      }
      size_t start = i;
      Directive d = parse(i);
      switch (d.op) {
        case 'A':
        case 'S': pad(out, print(arg(args, next, start), d.op == 'A' ? PrintStyle::Princ : PrintStyle::Prin1), d); break;
        case 'D':
        case 'B':
        case 'O':
        case 'X': pad(out, integer(arg(args, next, start), d.op), d); break;
        case 'F': out += fixed(arg(args, next, start), d, start); break;
        case 'P': {
          Value v = d.colon && next > 0 ? args[next - 1] : arg(args, next, start);
          bool one = v == Value::fixnum(1);
          out += d.at ? (one ? "y" : "ies") : (one ? "" : "s");
          break;
        }
        case '%': out.append(static_cast<size_t>(count(d, start)), '\n'); break;
        case '&': {
          bool fresh = out.empty() ? st_.at_line_start : out.back() == '\n';
          int64_t n = count(d, start);
          if (n > 0) out.append(static_cast<size_t>(fresh ? n - 1 : n), '\n');
          break;
        }
        case '~': out.append(static_cast<size_t>(count(d, start)), '~'); break;
        case '\n':
          while (i < end && (control_[i] == ' ' || control_[i] == '\t')) ++i;
          break;
        case '^':
          if (next >= args.size()) return false;
          break;
        case '{': {
          size_t close = matching_brace(i, start);
          Value l = arg(args, next, start);
          if (!l.is_list()) type_error(l, "LIST", loc_);
          std::vector<Value> items = to_vector(l);
          size_t inner = 0;
          while (inner < items.size()) {
            size_t before = inner;
            if (!run(i, close, items, inner, out)) break;
            if (inner == before) break;  // the body consumes nothing: stop instead of looping
          }
          i = close + 2;
          break;
        }
        default:
          throw Error(fmt::format("unsupported FORMAT directive {} in \"{}\"", control_.substr(start, i - start), control_), loc_);
      }
    }
    return true;
  }

 private:
  Directive parse(size_t& i) {
    Directive d;
    ++i;  // '~'
    while (true) {
      if (i < control_.size() && (std::isdigit(static_cast<unsigned char>(control_[i])) || control_[i] == '-' || control_[i] == '+')) {
        d.params.push_back(number(i));
      } else if (i < control_.size() && control_[i] == '\'' && i + 1 < control_.size()) {
        d.params.push_back(static_cast<int64_t>(static_cast<unsigned char>(control_[i + 1])));
        i += 2;
      } else if (i < control_.size() && control_[i] == ',') {
        d.params.push_back(std::nullopt);
      }
      if (i < control_.size() && control_[i] == ',') {
        ++i;
        continue;
      }
      break;
    }
    while (i < control_.size() && (control_[i] == ':' || control_[i] == '@')) {
      (control_[i] == ':' ? d.colon : d.at) = true;
      ++i;
    }
    if (i >= control_.size()) throw Error(fmt::format("FORMAT control string \"{}\" ends inside a directive", control_), loc_);
    d.op = static_cast<char>(std::toupper(static_cast<unsigned char>(control_[i++])));
    return d;
  }

  // A numeric prefix parameter at control_[i]: an optional sign and digits, at most
  // kMaxParameter in magnitude (a column count or repeat count beyond it is a typo, not a
  // request for gigabytes of padding).
  int64_t number(size_t& i) {
    const size_t start = i;
    bool negative = control_[i] == '-';
    if (control_[i] == '-' || control_[i] == '+') ++i;
    int64_t value = 0;
    size_t digits = 0;
    for (; i < control_.size() && std::isdigit(static_cast<unsigned char>(control_[i])); ++i, ++digits)
      if (value <= kMaxParameter) value = value * 10 + (control_[i] - '0');
    if (digits == 0)
      throw Error(fmt::format("FORMAT: expected digits after '{}' at index {} of \"{}\"", control_[start], start, control_), loc_);
    if (value > kMaxParameter)
      throw Error(fmt::format("FORMAT: parameter {} at index {} of \"{}\" exceeds {}", control_.substr(start, i - start), start,
                              control_, kMaxParameter),
                  loc_);
    return negative ? -value : value;
  }

  Value arg(Args args, size_t& next, size_t at) {
    if (next >= args.size())
      throw Error(fmt::format("FORMAT: no argument left for the directive at index {} of \"{}\"", at, control_), loc_);
    return args[next++];
  }

  // A repeat count (~n%, ~n&, ~n~); a negative one is an error, not a huge size_t.
  int64_t count(const Directive& d, size_t at) const {
    int64_t n = !d.params.empty() && d.params[0] ? *d.params[0] : 1;
    if (n < 0) throw Error(fmt::format("FORMAT: negative repeat count {} at index {} of \"{}\"", n, at, control_), loc_);
    return n;
  }

  // Column padding: ~mincolA pads on the right (~mincol@A on the left); ~mincolD on the left.
  static void pad(std::string& out, const std::string& text, const Directive& d) {
    size_t mincol = !d.params.empty() && d.params[0] ? static_cast<size_t>(std::max<int64_t>(0, *d.params[0])) : 0;
    char padchar = d.params.size() > 1 && d.params[1] ? static_cast<char>(*d.params[1]) : ' ';
    size_t fill = text.size() < mincol ? mincol - text.size() : 0;
    bool left = d.op == 'A' || d.op == 'S' ? d.at : true;
    if (left) out.append(fill, padchar);
    out += text;
    if (!left) out.append(fill, padchar);
  }

  std::string integer(Value v, char op) {
    if (!is_integer(v)) return print(v, PrintStyle::Princ);
    int base = op == 'B' ? 2 : op == 'O' ? 8 : op == 'X' ? 16 : 10;
    if (base == 10) return print(v, PrintStyle::Princ);
    int128 n = integer_value(v);
    bool negative = n < 0;
    std::string digits;
    do {
      int d = static_cast<int>(negative ? -(n % base) : n % base);
      digits.push_back("0123456789ABCDEF"[d]);
      n /= base;
    } while (n != 0);
    if (negative) digits.push_back('-');
    return std::string(digits.rbegin(), digits.rend());
  }

  std::string fixed(Value v, const Directive& d, size_t at) {
    if (!v.is_number()) return print(v, PrintStyle::Princ);
    int64_t width = !d.params.empty() && d.params[0] ? *d.params[0] : 0;
    std::optional<int64_t> digits;
    if (d.params.size() > 1) digits = d.params[1];
    if (digits && *digits < 0)
      throw Error(fmt::format("FORMAT: negative digit count {} at index {} of \"{}\"", *digits, at, control_), loc_);
    std::string text;
    if (digits) {
      text = fmt::format("{:.{}f}", num::to_c_double(v, loc_), static_cast<int>(*digits));
    } else {
      text = print(num::to_float(v, nullptr, loc_), PrintStyle::Princ);
      if (auto e = text.find_first_of("ed"); e != std::string::npos)
        text = fmt::format("{}", num::to_c_double(v, loc_));
    }
    if (d.at && num::to_c_double(v, loc_) >= 0) text = "+" + text;
    if (static_cast<int64_t>(text.size()) < width) text.insert(0, static_cast<size_t>(width) - text.size(), ' ');
    return text;
  }

  size_t matching_brace(size_t from, size_t start) {
    int depth = 1;
    for (size_t j = from; j + 1 < control_.size(); ++j) {
      if (control_[j] != '~') continue;
      size_t k = j + 1;
      while (k < control_.size() && (std::isdigit(static_cast<unsigned char>(control_[k])) || control_[k] == ',' ||
                                     control_[k] == ':' || control_[k] == '@'))
        ++k;
      if (k >= control_.size()) break;
      if (control_[k] == '{') ++depth;
      if (control_[k] == '}' && --depth == 0) return k - 1;
      j = k;
    }
    throw Error(fmt::format("FORMAT: ~{{ at index {} has no matching ~}} in \"{}\"", start, control_), loc_);
  }

  State& st_;
  const std::string& control_;
  SourceLoc loc_;
};

// Where output to a stream designator goes: true for the output stream, false for a string.
void emit(State& st, Value stream, const std::string& text, SourceLoc loc) {
  if (stream.is_nil() || stream == T) {
    st.write(text);
    return;
  }
  if (stream == sym(":ERROR-OUTPUT")) {
    std::cerr << text;
    return;
  }
  throw Error(fmt::format("unsupported output stream {}", print(stream)), loc);
}

Value format_fn(State& st, Args a, SourceLoc loc) {
  if (!a[1].is_string()) type_error(a[1], "STRING", loc);
  std::string text = format_string(st, as_string(a[1]), a.subspan(2), loc);
  if (a[0].is_nil()) return Heap::global().string(std::move(text));
  emit(st, a[0], text, loc);
  return NIL;
}

Value stream_arg(Args a, size_t i) { return a.size() > i ? a[i] : T; }

Value print_fn(State& st, Args a, SourceLoc loc) {
  emit(st, stream_arg(a, 1), fmt::format("\n{} ", print(a[0], PrintStyle::Prin1)), loc);
  return a[0];
}
Value prin1_fn(State& st, Args a, SourceLoc loc) {
  emit(st, stream_arg(a, 1), print(a[0], PrintStyle::Prin1), loc);
  return a[0];
}
Value princ_fn(State& st, Args a, SourceLoc loc) {
  emit(st, stream_arg(a, 1), print(a[0], PrintStyle::Princ), loc);
  return a[0];
}
Value terpri_fn(State& st, Args a, SourceLoc loc) {
  emit(st, stream_arg(a, 0), "\n", loc);
  return NIL;
}
Value fresh_line_fn(State& st, Args a, SourceLoc loc) {
  if (st.at_line_start) return NIL;
  emit(st, stream_arg(a, 0), "\n", loc);
  return T;
}
Value write_string_fn(State& st, Args a, SourceLoc loc) {
  if (!a[0].is_string()) type_error(a[0], "STRING", loc);
  emit(st, stream_arg(a, 1), as_string(a[0]), loc);
  return a[0];
}
Value write_line_fn(State& st, Args a, SourceLoc loc) {
  if (!a[0].is_string()) type_error(a[0], "STRING", loc);
  emit(st, stream_arg(a, 1), as_string(a[0]) + "\n", loc);
  return a[0];
}
Value prin1_to_string(State&, Args a, SourceLoc) { return Heap::global().string(print(a[0], PrintStyle::Prin1)); }
Value princ_to_string(State&, Args a, SourceLoc) { return Heap::global().string(print(a[0], PrintStyle::Princ)); }

}  // namespace

std::string format_string(State& st, const std::string& control, std::span<const Value> args, SourceLoc loc) {
  Formatter f(st, control, loc);
  std::string out;
  size_t next = 0;
  f.run(0, control.size(), args, next, out);
  return out;
}

void register_format_builtins(State& st) {
  st.native("FORMAT", format_fn, 2);
  st.native("PRINT", print_fn, 1, 2);
  st.native("PRIN1", prin1_fn, 1, 2);
  st.native("PRINC", princ_fn, 1, 2);
  st.native("TERPRI", terpri_fn, 0, 1);
  st.native("FRESH-LINE", fresh_line_fn, 0, 1);
  st.native("WRITE-STRING", write_string_fn, 1, 2);
  st.native("WRITE-LINE", write_line_fn, 1, 2);
  st.native("PRIN1-TO-STRING", prin1_to_string, 1, 1);
  st.native("PRINC-TO-STRING", princ_to_string, 1, 1);
  st.native("WRITE-TO-STRING", prin1_to_string, 1, 1);
  for (const char* name : {"*STANDARD-OUTPUT*", "*TRACE-OUTPUT*", "*TERMINAL-IO*"}) {
    st.global_cell(intern(name)) = T;
    st.declare(intern(name), State::kSpecial);
  }
  st.global_cell(intern("*ERROR-OUTPUT*")) = sym(":ERROR-OUTPUT");
  st.declare(intern("*ERROR-OUTPUT*"), State::kSpecial);
}

}  // namespace sc::lisp
