// Case files that include one aircraft file (`aircraft: aircraft.yaml`) and override its keys by path.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/input.hpp"

namespace ff {

/// Resolves the includes of an opened case file in place (called when a case file is opened):
///  * `aircraft: PATH` (relative to the case file's folder) merges every top-level section of that file
///    (except `units` and `title`) into the case: a section or key the case lacks is taken from the
///    aircraft file; maps present in both are merged key by key; a value typed in both is an error (each
///    property is typed once). The aircraft file must declare the case's unit system. A derived aircraft
///    file names its base the same way (`aircraft: PATH`, relative to its own folder; the base may be derived
///    in turn, up to 8 levels; a file met twice on the chain is an include loop, an error at the `aircraft:`
///    that closes it): its sections are the base's, merged key by key with its own (typed once), then its
///    own `overrides:` (key paths of those sections) applied. Only a derived file has `overrides:`.
///  * `overrides: {KEY.PATH: VALUE, ...}` then replaces the value at each dotted key path of the resolved
///    case (`rotor.precone_deg: 2`), or scales it: `{scale: k}` multiplies a number or, at a table column
///    (`airframe.wing.sections.gj: {scale: 12}`), every row of that column. Every key above the last must
///    exist; the last may be new (the readers then check that it is a known key). `{from: FILE}` takes the
///    value the key path has in another aircraft file (relative to the folder of the file typing it, resolved
///    as an include; a loop back to a file on the chain is an error): a value typed once serving two decks.
/// Problems found later in taken sections are reported at the aircraft file's lines, problems in an
/// override's value at the case file's line. Throws InputError listing every include problem.
void resolve_case_includes(CaseFile& file, const std::string& case_path);

/// A copy of a YAML value without its marks (file lines): an override's value parsed from text carries the
/// override's own file and line instead (studies, the Python package).
[[nodiscard]] YAML::Node unmarked_copy(const YAML::Node& n);

/// One override given from outside the case file (a study case): the key path, its value (a plain value or
/// `{scale: k}`, as in `overrides:`), and where it was typed (for messages).
struct PathOverride {
  std::string key_path;
  YAML::Node value;
  std::string file;   ///< the file that typed it (the study file)
  int line = 0;
  std::string where;  ///< its key path in that file (e.g. "sweeps[0]")
};

/// While alive, resolve_case_includes applies `overrides` (after the file's own `overrides:`) to the case
/// file `case_path` when it is opened on this thread (not to other files it opens, nor on other threads; nested
/// scopes each apply to their own file, the innermost one naming a file winning):
/// each case of a study is its baseline file opened under its overrides, with no copy of the file written.
/// An override of the key path `aircraft` (a path relative to the case file's folder) includes that aircraft
/// file instead of the case's own.
class ScopedCaseOverrides {
 public:
  ScopedCaseOverrides(std::string case_path, std::vector<PathOverride> overrides);
  ScopedCaseOverrides(const ScopedCaseOverrides&) = delete;
  ScopedCaseOverrides& operator=(const ScopedCaseOverrides&) = delete;
  ~ScopedCaseOverrides();

  std::string case_path;
  std::vector<PathOverride> overrides;
  /// The scope alive when this one was made (scopes nest: a study case's baseline and the case file it names).
  [[nodiscard]] const ScopedCaseOverrides* previous() const { return previous_; }

 private:
  const ScopedCaseOverrides* previous_;
};

}  // namespace ff
