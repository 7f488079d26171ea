#include "api/shop_session.hpp"

#include <fmt/format.h>

#include "shop/loader/checks.hpp"
#include "support/diagnostic.hpp"

namespace sc::api {

namespace {

// Runs `load` with the interpreter polling `limits`.
template <typename Load>
void under_limits(lisp::Interpreter& interpreter, const SearchLimits& limits, Load&& load) {
  const LimitGuard guard(limits);
  interpreter.set_poll([&guard] { guard.check_clock_and_memory(); });
  struct Unpoll {
    lisp::Interpreter& in;
    ~Unpoll() { in.set_poll(nullptr); }
  } unpoll{interpreter};
  load();
}

}  // namespace

void ShopSession::load(const std::vector<std::string>& files, const SearchLimits& limits) {
  under_limits(interpreter, limits, [&] {
    for (const auto& f : files) loader.load_file(f);
  });
}

void ShopSession::load_text(const std::string& name, const std::string& text, const SearchLimits& limits) {
  under_limits(interpreter, limits, [&] { loader.load_text(name, text); });
}

std::vector<const shop::Problem*> ShopSession::select(const std::string& name) const {
  std::vector<const shop::Problem*> out;
  if (name.empty()) {
    for (const auto& p : loader.problems()) out.push_back(&p);
    if (out.empty()) throw Error("the files define no problem (defproblem / make-problem)");
    return out;
  }
  const auto id = shop::Loader::read_symbol(name);
  const shop::Problem* p = loader.find_problem(id);
  if (p == nullptr) {
    std::string known;
    for (const auto& q : loader.problems()) known += (known.empty() ? "" : ", ") + lisp::SymbolTable::global().name(q.name);
    throw Error(fmt::format("no problem named {} (defined: {})", lisp::SymbolTable::global().name(id),
                            known.empty() ? "none" : known));
  }
  out.push_back(p);
  return out;
}

const shop::Domain& ShopSession::domain_for(const shop::Problem& problem, const std::string& domain_name) const {
  const lisp::SymbolId explicit_domain = domain_name.empty() ? 0 : shop::Loader::read_symbol(domain_name);
  const shop::Domain& d = loader.domain_for(problem, explicit_domain);
  if (checked_domains_.insert(d.name).second) shop::check_domain(d);
  shop::check_problem(d, problem);
  return d;
}

}  // namespace sc::api
