// One command of the table run as the command line runs it, without a command line (the Python package).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace ff::app {

/// The command names, in `featherfold --help` order ("modes blade", "fan", ...).
[[nodiscard]] std::vector<std::string> command_names();

/// What to run: a command of the table, its input, its output folder and its own options as its command
/// line spells them.
struct CommandRun {
  std::string command;                 ///< "flutter", "modes blade", ...
  std::string input;                   ///< the case (study, history, airfoil table) as on the command line
  std::filesystem::path out;           ///< output folder ("" = the command's default)
  int jobs = 1;                        ///< -j/--jobs of the commands that take it
  bool report = false;                 ///< --report of the commands that take it
  std::vector<std::string> arguments;  ///< the command's own options: {"--end-time", "0.1"}
};

/// A command name or option that the command line would refuse (exit code 2 there).
class OptionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Runs it as `featherfold` does once its command line is parsed (app::execute): its own options parsed
/// by its option definitions, the output folder prepared, load -> run -> write, report.html when asked.
/// Returns the exit code of a command that ran (0, kIncompleteRun, kInterrupted, kStudyCasesFailed);
/// throws what the command throws (InputError, OutputError, SolverError, std::invalid_argument), and
/// OptionError.
int run_command(const CommandRun& run);

}  // namespace ff::app
