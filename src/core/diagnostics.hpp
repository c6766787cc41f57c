// Input problems collected during validation and reported all at once (file, line, key path, expected, found).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace ff {

/// One problem with a user's input.
struct InputIssue {
  std::string file;
  int line = 0;  ///< 1-based; 0 when unknown
  std::string key_path;
  std::string expected;
  std::string found;
  [[nodiscard]] std::string format() const;
};

/// Thrown when an input file has one or more problems; what() lists them all.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputIssue> issues);
  [[nodiscard]] const std::vector<InputIssue>& issues() const { return issues_; }

 private:
  std::vector<InputIssue> issues_;
};

/// Collects issues so that every problem of a file is reported in one go.
class Diagnostics {
 public:
  /// Records an issue; its file is replaced by the origin of the longest key-path prefix set below.
  void add(InputIssue issue);
  /// Issues whose key path is `key_prefix` or lies below it come from `file` (a section a case file took
  /// from its `aircraft:` file, or an override typed in the case; see core/case_include.hpp), at `line`
  /// when it is given (an override: the key it replaces may carry the line of another file) or when they
  /// carry none.
  void set_origin(std::string key_prefix, std::string file, int line = 0);
  /// The issue with the file (and line) that add() would give it, not recorded: where a key was typed, for a
  /// problem found later (when the case is assembled).
  [[nodiscard]] InputIssue located(InputIssue issue) const;
  [[nodiscard]] bool empty() const { return issues_.empty(); }
  [[nodiscard]] const std::vector<InputIssue>& issues() const { return issues_; }
  /// Throws InputError if any issue was recorded.
  void throw_if_any() const;

 private:
  std::vector<InputIssue> issues_;
  struct Origin {
    std::string prefix, file;
    int line = 0;
  };
  std::vector<Origin> origins_;
};

/// Internal invariant violated: a bug in featherfold, not in the user's input.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Always-on check of an internal invariant.
#define FF_ASSERT(cond, msg)                                                                    \
  do {                                                                                          \
    if (!(cond))                                                                                \
      throw ::ff::InternalError(std::string("internal error: ") + (msg) + " [" #cond "] at " + \
                                __FILE__ + ":" + std::to_string(__LINE__));                     \
  } while (false)

/// A numerical solution failed (no convergence, singular system, blow-up); carries a hint.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ff
