// Case-file airfoil list: bundled tables or table files by radius, r/R ranges checked to join without gaps.
#include "io/airfoil_input.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "aero/airfoil_file.hpp"
#include "aero/airfoil_set.hpp"
#include "core/diagnostics.hpp"

namespace ff::io {
namespace {
// Range ends written as decimals in the file; ends closer than this join.
constexpr double kTableJoinTolerance = 1e-12;
}  // namespace

AirfoilList read_airfoils(CaseNode& parent, const std::filesystem::path& case_dir, double radius) {
  auto& diag = parent.context().diagnostics;
  const std::size_t issues_before = diag.issues().size();
  std::string bundled;
  for (const auto& n : aero::bundled_airfoil_names()) bundled += (bundled.empty() ? "" : ", ") + n;

  struct Entry {
    model::AirfoilAssignment airfoil;
    double r_lo = 0, r_hi = 1;
    std::size_t item = 0;
    InputIssue at;  // where the table or file was typed
  };
  std::vector<Entry> entries;
  std::vector<CaseNode> items = parent.list("airfoils");
  if (items.empty() && parent.has("airfoils"))
    parent.problem("airfoils", "a non-empty list of airfoil sections", "an empty list");

  for (std::size_t i = 0; i < items.size(); ++i) {
    CaseNode& item = items[i];
    Entry s;
    s.item = i;
    s.airfoil.name = item.text("name");
    bool named = false;
    const bool has_table = item.has("table");
    const bool has_file = item.has("file");
    if (has_table == has_file) {
      item.problem(has_table ? "file" : "", "exactly one of 'table' (a bundled table: " + bundled + ") or 'file'",
                   has_table ? "both" : "neither");
      item.mark_used("table");
      item.mark_used("file");
    } else if (has_table) {
      const std::string t = item.text("table");
      if (std::find(aero::bundled_airfoil_names().begin(), aero::bundled_airfoil_names().end(), t) ==
          aero::bundled_airfoil_names().end()) {
        item.problem("table", "one of the bundled airfoil tables: " + bundled, "'" + t + "'");
      } else {
        s.airfoil.table = t;
        s.at = diag.located({parent.context().file, item.line_of("table"), item.path() + ".table", "", ""});
        named = true;
      }
    } else {
      const std::string f = item.text("file");
      const std::filesystem::path path = case_dir / f;
      const std::string expected = "an existing C81 (.c81) or CSV (.csv) airfoil table file, relative to the case file";
      if (!aero::is_airfoil_file(path)) {
        item.problem("file", expected, fmt::format("'{}' (extension '{}')", f, path.extension().string()));
      } else if (std::error_code no_file; !std::filesystem::is_regular_file(path, no_file)) {  // (too long: no file)
        item.problem("file", expected, fmt::format("'{}' (no such file: {})", f, path.string()));
      } else {
        s.airfoil.table = path.string();
        s.at = diag.located({parent.context().file, item.line_of("file"), item.path() + ".file", "", ""});
        named = true;
      }
    }
    const std::size_t before_range = diag.issues().size();
    const auto r = item.numbers("r_over_R", dim::none, Check::in_range(0.0, 1.0));
    if (r.size() != 2 || !(r[0] < r[1])) {
      if (diag.issues().size() == before_range)  // numbers() has not reported it already
        item.problem("r_over_R", "a range [lo, hi] of r/R with 0 <= lo < hi <= 1",
                     r.size() == 2 ? fmt::format("[{}, {}]", r[0], r[1]) : fmt::format("{} valid numbers", r.size()));
      continue;
    }
    s.r_lo = r[0];
    s.r_hi = r[1];
    s.airfoil.from_radius = r[0] * radius;
    s.airfoil.to_radius = r[1] * radius;
    if (named) entries.push_back(std::move(s));
  }

  // Ranges, in order of r/R, must join end to start and reach the tip.
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.r_lo < b.r_lo; });
  for (std::size_t k = 1; k < entries.size(); ++k) {
    const auto& p = entries[k - 1];
    const auto& e = entries[k];
    const auto found_range = fmt::format("[{}, {}]", e.r_lo, e.r_hi);
    const auto expected = fmt::format("a range starting at r/R {}, where '{}' (airfoils[{}]) ends", p.r_hi,
                                      p.airfoil.name, p.item);
    if (e.r_lo < p.r_hi - kTableJoinTolerance)
      items[e.item].problem("r_over_R", expected,
                            fmt::format("{}, overlapping '{}' [{}, {}]", found_range, p.airfoil.name,
                                        p.r_lo, p.r_hi));
    else if (e.r_lo > p.r_hi + kTableJoinTolerance)
      items[e.item].problem("r_over_R", expected,
                            fmt::format("{}, leaving r/R {} to {} without an airfoil", found_range, p.r_hi,
                                        e.r_lo));
  }
  if (!entries.empty() && entries.back().r_hi < 1.0 - kTableJoinTolerance)
    items[entries.back().item].problem("r_over_R", "the outermost range to end at the blade tip, r/R = 1",
                                       fmt::format("[{}, {}]", entries.back().r_lo,
                                                   entries.back().r_hi));
  items.clear();  // reports unknown keys of the entries
  if (diag.issues().size() > issues_before) diag.throw_if_any();
  AirfoilList list;
  for (auto& e : entries) {
    list.airfoils.push_back(std::move(e.airfoil));
    list.at.push_back(std::move(e.at));
  }
  return list;
}

aero::AirfoilTable load_airfoil(const std::string& name_or_file) {
  const auto& names = aero::bundled_airfoil_names();
  if (std::find(names.begin(), names.end(), name_or_file) != names.end()) return *aero::bundled_airfoil(name_or_file);
  const std::filesystem::path p(name_or_file);
  if (aero::is_airfoil_file(p)) return aero::read_airfoil_file(p);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError({{name_or_file, 0, "", "a bundled table (" + known + ") or a file ending in .c81 or .csv",
                     "'" + name_or_file + "'"}});
}

}  // namespace ff::io
