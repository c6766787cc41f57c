// featherfold command line: featherfold <command> <case.yaml> [-o|--out DIR], one table of commands.
#include <CLI/CLI.hpp>

#include <csignal>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <stdexcept>

#ifdef FEATHERFOLD_FPE_TRAP
#include <cfenv>
#endif

#include "command.hpp"
#include "core/diagnostics.hpp"
#include "core/output.hpp"
#include "core/thread_pool.hpp"

namespace fs = std::filesystem;
using namespace ff;

namespace {

// Groups of commands ("modes blade", "modes airframe") and their help.
const std::map<std::string, std::string> kGroups{
    {"modes", "Normal modes: `modes blade CASE` or `modes airframe CASE`"}};

// The options every command takes, added once for each.
void add_common_options(CLI::App& cmd, const app::Command& c, app::CommonOptions& common) {
  if (c.takes_out) cmd.add_option("-o,--out", common.out, "output folder (default " + c.default_out_help + ")");
  if (c.takes_report)
    cmd.add_flag("--report", common.report, "also write report.html (charts of the results) into the output folder");
  if (c.takes_jobs)
    cmd.add_option("-j,--jobs", common.jobs, "threads for independent cases (default: the number of cores); results do not depend on it")
        ->check(CLI::PositiveNumber);
}

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void on_sigint(int) { g_interrupted = 1; }

// SIGINT sets the flag an interruptible command polls; the handler resets itself, so a second SIGINT kills.
void catch_sigint() {
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const OutputError& e) {
    std::cerr << "featherfold: " << e.what() << "\n";
    return app::kOutputFailed;
  } catch (const InputError& e) {
    std::cerr << "featherfold: " << e.what();
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "featherfold: the model is not valid: " << e.what() << "\n";
    return 2;
  } catch (const SolverError& e) {
    std::cerr << "featherfold: solver failed: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "featherfold: " << e.what() << "\n";
    return 4;
  }
}

}  // namespace

bool app::interrupted() { return g_interrupted != 0; }

int main(int argc, char** argv) {
#ifdef FEATHERFOLD_FPE_TRAP
  feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
#endif
  // A file-size limit (ulimit -f) makes write() fail with EFBIG, reported with the file name, instead of
  // killing the process half-way through a file.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"featherfold: aeroelastic analysis of tilt-rotor and folding-proprotor aircraft\n"
               "(after AFFDL-TR-71-7, Yen, Weber and Gaffey, 1971)"};
  app.require_subcommand(1);
  const auto commands = app::command_table();
  std::map<std::string, CLI::App*> groups;
  std::string input;
  app::CommonOptions common;
  common.jobs = default_jobs();
  int rc = 0;

  for (const auto& c : commands) {
    CLI::App* parent = &app;
    std::string name = c.name;
    if (const auto space = name.find(' '); space != std::string::npos) {
      const auto group = name.substr(0, space);
      name = name.substr(space + 1);
      auto& g = groups[group];
      if (!g) {
        g = app.add_subcommand(group, kGroups.at(group));
        g->require_subcommand(1);
      }
      parent = g;
    }
    auto* cmd = parent->add_subcommand(name, c.help);
    auto* in = cmd->add_option(c.input_name, input, c.input_help)->required();
    if (c.input_is_file) in->check(CLI::ExistingFile);
    add_common_options(*cmd, c, common);
    if (c.options) c.options(*cmd);
    if (!c.footer.empty()) cmd->footer(c.footer);
    cmd->callback([&rc, &input, &common, &c] {
      const app::Invocation inv{input, common.out.empty() ? c.default_out(input) : fs::path(common.out), &common};
      rc = app::execute(c, inv, [&c](const std::function<int()>& body) {
        return guarded([&] {
          if (c.interruptible) catch_sigint();
          return body();
        });
      });
    });
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every command-line mistake is an input error (exit code 2)
    return app.exit(e) == 0 ? 0 : 2;
  }
  return rc;
}
