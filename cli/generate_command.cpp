// shopchimp generate race|dwr --seed S --goals K [--form chimp|shop2] [-o FILE | --out-dir DIR]
// Writes a seeded problem like the thesis's evaluation problems (Tables C.1 and C.2): the
// same seed and size always give the same bytes. With --out-dir every form of the problem
// is written as DIR/<name>.pdl (CHIMP) and, for RACE, DIR/<name>.lisp (SHOP2).
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "generators/dwr_problem.hpp"
#include "generators/race_problem.hpp"
#include "support/diagnostic.hpp"
#include "support/output_file.hpp"

namespace sc::cli {
namespace {

struct GenerateArgs {
  std::string kind;
  uint64_t seed = 1;
  int goals = 2;
  std::string form = "chimp";
  std::string output;
  std::string out_dir;
};

struct Written {
  std::string name;
  std::vector<std::pair<std::string, std::string>> forms;  // (form, text)
};

Written generate(const GenerateArgs& a) {
  if (a.kind == "race") {
    auto p = generators::generate_race(a.seed, a.goals);
    return {p.name, {{"chimp", generators::race_chimp_problem(p)}, {"shop2", generators::race_shop2_problem(p)}}};
  }
  if (a.kind == "dwr") {
    auto p = generators::generate_dwr(a.seed, a.goals);
    return {p.name, {{"chimp", generators::dwr_chimp_problem(p)}, {"shop2", generators::dwr_shop2_problem(p)}}};
  }
  throw Error(fmt::format("expected race or dwr, found '{}'", a.kind));
}

void run_generate(const GenerateArgs& a) {
  Written w = generate(a);
  if (!a.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out_dir, ec);
    if (ec) throw Error(fmt::format("{}: cannot create directory: {}", a.out_dir, ec.message()));
    for (const auto& [form, text] : w.forms) {
      std::string path = fmt::format("{}/{}.{}", a.out_dir, w.name, form == "chimp" ? "pdl" : "lisp");
      write_file(path, text);
      fmt::print("{}\n", path);
    }
    return;
  }
  for (const auto& [form, text] : w.forms) {
    if (form != a.form) continue;
    if (a.output.empty()) {
      fmt::print("{}", text);
    } else {
      write_file(a.output, text);
    }
    return;
  }
  throw Error(fmt::format("--form: {} problems are written as chimp or shop2, not '{}'", a.kind, a.form));
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand("generate", "Write a seeded RACE or DWR problem like the thesis's evaluation");
  cmd->add_option("KIND", args->kind, "race (move_object goals) or dwr (robot_bring tasks)")->required();
  cmd->add_option("--seed", args->seed, "Random seed (default 1)");
  cmd->add_option("--goals", args->goals, "Number of goal tasks (default 2)");
  cmd->add_option("--form", args->form, "chimp (default) or shop2");
  cmd->add_option("-o,--output", args->output, "Write to this file instead of stdout");
  cmd->add_option("--out-dir", args->out_dir, "Write every form as DIR/<name>.pdl / .lisp and print the paths");
  cmd->callback([args] { run_generate(*args); });
}

}  // namespace sc::cli
