// Formatting of input problems.
#include "core/diagnostics.hpp"

#include <fmt/format.h>

namespace ff {
namespace {
std::string join(const std::vector<InputIssue>& issues) {
  std::string msg = issues.size() == 1 ? "1 problem in input:\n"
                                       : fmt::format("{} problems in input:\n", issues.size());
  for (const auto& i : issues) msg += "  " + i.format() + "\n";
  return msg;
}
}  // namespace

std::string InputIssue::format() const {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line > 0) where += fmt::format(":{}", line);
  return fmt::format("{}: {}: expected {}, found {}", where, key_path.empty() ? "(top level)" : key_path,
                     expected, found);
}

InputError::InputError(std::vector<InputIssue> issues)
    : std::runtime_error(join(issues)), issues_(std::move(issues)) {}

void Diagnostics::set_origin(std::string key_prefix, std::string file, int line) {
  origins_.push_back({std::move(key_prefix), std::move(file), line});
}

void Diagnostics::add(InputIssue issue) { issues_.push_back(located(std::move(issue))); }

InputIssue Diagnostics::located(InputIssue issue) const {
  std::size_t best = 0;
  const bool no_line = issue.line == 0;
  for (const auto& [prefix, file, line] : origins_) {
    const auto& k = issue.key_path;
    const bool below = k.size() == prefix.size() ||
                       (k.size() > prefix.size() && (k[prefix.size()] == '.' || k[prefix.size()] == '['));
    if (prefix.size() >= best && k.compare(0, prefix.size(), prefix) == 0 && below) {
      best = prefix.size();
      issue.file = file;
      // an override's origin carries its line: the value's own mark (if any) is in another file
      if (no_line || line > 0) issue.line = line;
    }
  }
  return issue;
}

void Diagnostics::throw_if_any() const {
  if (!issues_.empty()) throw InputError(issues_);
}

}  // namespace ff
