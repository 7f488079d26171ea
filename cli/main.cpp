// shopchimp: one program, one subcommand per job. Errors in the input are reported as
// "file:line:col: error: ..." with exit code 2; a search stopped by a limit exits with 3.
// The codes are listed in cli/commands.hpp and the README.
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string_view>

#include "cli/commands.hpp"
#include "cli/exception_exit.hpp"

namespace {

// Everything a subcommand printed must reach standard output: a full disk or a closed
// descriptor is an error, not a silent success.
int finish_output(int code) {
  errno = 0;
  std::cout.flush();
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || std::cout.fail();
  if (!failed) return code;
  fmt::print(stderr, "error: cannot write standard output: {}\n", std::strerror(errno != 0 ? errno : EIO));
  return sc::cli::kBadInput;
}

int run(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : sc::cli::kBadInput;
  } catch (...) {
    return sc::cli::report_exception(std::current_exception(), stderr);
  }
  return sc::cli::exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  // A closed standard output would be reused by the next file opened (a Gantt chart would
  // receive the plan): refuse to start instead.
  if (fcntl(STDOUT_FILENO, F_GETFD) == -1) {
    fmt::print(stderr, "error: cannot write standard output: it is closed\n");
    return sc::cli::kBadInput;
  }
  CLI::App app{"shopchimp: hierarchical task planning for robots (SHOP2-compatible HTN planning and CHIMP hybrid planning)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shopchimp 0.1.0");
  // Setting up a subcommand's options costs more than planning a small problem's search
  // (about a million instructions for all seven), so when the first argument names one, only
  // that one is set up; otherwise (--help, --version, a mistyped name) all of them, in the
  // order the help lists them.
  struct Command {
    std::string_view name;
    void (*add)(CLI::App&);
  };
  static constexpr Command kCommands[] = {
      {"parallelize", sc::cli::add_parallelize_command}, {"compare", sc::cli::add_compare_command},
      {"chimp", sc::cli::add_chimp_command},             {"shop", sc::cli::add_shop_command},
      {"validate", sc::cli::add_validate_command},       {"translate", sc::cli::add_translate_command},
      {"generate", sc::cli::add_generate_command},
  };
  const Command* named = nullptr;
  if (argc > 1)
    for (const Command& c : kCommands)
      if (c.name == argv[1]) named = &c;
  if (named != nullptr) {
    named->add(app);
  } else {
    for (const Command& c : kCommands) c.add(app);
  }
  return finish_output(run(app, argc, argv));
}
