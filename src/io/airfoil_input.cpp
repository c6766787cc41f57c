// Case-file airfoil list: bundled tables or table files, r/R ranges checked to join without gaps.
#include "io/airfoil_input.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "aero/airfoil_csv.hpp"
#include "aero/c81.hpp"
#include "core/diagnostics.hpp"

namespace ff::io {
namespace {
// Range ends written as decimals in the file; ends closer than this join.
constexpr double kTableJoinTolerance = 1e-12;

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}
}  // namespace

aero::AirfoilSet read_airfoil_set(CaseNode& parent, const std::filesystem::path& case_dir) {
  auto& diag = parent.context().diagnostics;
  const std::size_t issues_before = diag.issues().size();
  std::string bundled;
  for (const auto& n : aero::bundled_airfoil_names()) bundled += (bundled.empty() ? "" : ", ") + n;

  struct Entry {
    aero::AirfoilSection section;
    std::size_t item;
  };
  std::vector<Entry> entries;
  std::vector<CaseNode> items = parent.list("airfoils");
  if (items.empty() && parent.has("airfoils"))
    parent.problem("airfoils", "a non-empty list of airfoil sections", "an empty list");
  std::map<std::filesystem::path, std::shared_ptr<const aero::AirfoilTable>> file_cache;

  for (std::size_t i = 0; i < items.size(); ++i) {
    CaseNode& item = items[i];
    aero::AirfoilSection s;
    s.name = item.text("name");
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
        try {
          s.table = aero::bundled_airfoil(t);
        } catch (const InputError& e) {
          for (const auto& issue : e.issues()) diag.add(issue);
        }
      }
    } else {
      const std::string f = item.text("file");
      const std::filesystem::path path = case_dir / f;
      const std::string ext = lower_extension(path);
      const std::string expected = "an existing C81 (.c81) or CSV (.csv) airfoil table file, relative to the case file";
      if (ext != ".c81" && ext != ".csv") {
        item.problem("file", expected, fmt::format("'{}' (extension '{}')", f, path.extension().string()));
      } else if (!std::filesystem::is_regular_file(path)) {
        item.problem("file", expected, fmt::format("'{}' (no such file: {})", f, path.string()));
      } else {
        const auto key = std::filesystem::weakly_canonical(path);
        auto it = file_cache.find(key);
        if (it != file_cache.end()) {
          s.table = it->second;
        } else {
          try {
            const aero::AirfoilReadOptions opt{aero::AlphaCoverage::full_circle, "table read from file"};
            s.table = std::make_shared<const aero::AirfoilTable>(
                ext == ".c81" ? aero::read_c81_file(path, opt) : aero::read_airfoil_csv_file(path, opt));
            file_cache[key] = s.table;
          } catch (const InputError& e) {
            for (const auto& issue : e.issues()) diag.add(issue);
          }
        }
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
    if (s.table) entries.push_back({std::move(s), i});
  }

  // Ranges, in order of r/R, must join end to start and reach the tip.
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.section.r_lo < b.section.r_lo; });
  for (std::size_t k = 1; k < entries.size(); ++k) {
    const auto& p = entries[k - 1];
    const auto& e = entries[k];
    const auto found_range = fmt::format("[{}, {}]", e.section.r_lo, e.section.r_hi);
    const auto expected = fmt::format("a range starting at r/R {}, where '{}' (airfoils[{}]) ends", p.section.r_hi,
                                      p.section.name, p.item);
    if (e.section.r_lo < p.section.r_hi - kTableJoinTolerance)
      items[e.item].problem("r_over_R", expected,
                            fmt::format("{}, overlapping '{}' [{}, {}]", found_range, p.section.name,
                                        p.section.r_lo, p.section.r_hi));
    else if (e.section.r_lo > p.section.r_hi + kTableJoinTolerance)
      items[e.item].problem("r_over_R", expected,
                            fmt::format("{}, leaving r/R {} to {} without an airfoil", found_range, p.section.r_hi,
                                        e.section.r_lo));
  }
  if (!entries.empty() && entries.back().section.r_hi < 1.0 - kTableJoinTolerance)
    items[entries.back().item].problem("r_over_R", "the outermost range to end at the blade tip, r/R = 1",
                                       fmt::format("[{}, {}]", entries.back().section.r_lo,
                                                   entries.back().section.r_hi));
  items.clear();  // reports unknown keys of the entries
  if (diag.issues().size() > issues_before) diag.throw_if_any();
  std::vector<aero::AirfoilSection> sections;
  for (auto& e : entries) sections.push_back(std::move(e.section));
  return aero::AirfoilSet(std::move(sections));
}

aero::AirfoilTable load_airfoil(const std::string& name_or_file) {
  const auto& names = aero::bundled_airfoil_names();
  if (std::find(names.begin(), names.end(), name_or_file) != names.end()) return *aero::bundled_airfoil(name_or_file);
  const std::filesystem::path p(name_or_file);
  const auto ext = p.extension().string();
  if (ext == ".c81" || ext == ".C81") return aero::read_c81_file(p);
  if (ext == ".csv") return aero::read_airfoil_csv_file(p);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError({{name_or_file, 0, "", "a bundled table (" + known + ") or a file ending in .c81 or .csv",
                     "'" + name_or_file + "'"}});
}

}  // namespace ff::io
