// shopchimp: one program, one subcommand per job. Errors in the input are reported as
// "file:line:col: error: ..." with exit code 2; a search stopped by a limit exits with 3.
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"

int main(int argc, char** argv) {
  CLI::App app{"shopchimp: hierarchical task planning for robots (SHOP2-compatible HTN planning and CHIMP hybrid planning)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shopchimp 0.1.0");
  sc::cli::add_parallelize_command(app);
  sc::cli::add_compare_command(app);
  sc::cli::add_chimp_command(app);
  sc::cli::add_shop_command(app);
  sc::cli::add_validate_command(app);
  sc::cli::add_translate_command(app);
  sc::cli::add_generate_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : sc::cli::kBadInput;
  } catch (const sc::Error& e) {
    fmt::print(stderr, "{}\n", e.render());
    return sc::cli::kBadInput;
  } catch (const sc::LimitReached& e) {
    fmt::print(stderr, "search stopped: {}\n", e.what());
    return sc::cli::kLimitReached;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "search stopped: out of memory\n");
    return sc::cli::kLimitReached;
  }
  return sc::cli::exit_code;
}
