// C81 airfoil table reader and writer: fixed 7-column fields, 9 per line, continuation lines.
#include "aero/c81.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <optional>
#include <ostream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "core/diagnostics.hpp"
#include "core/text.hpp"

namespace ff::aero {
namespace {

constexpr std::size_t kField = 7;       // columns per number
constexpr std::size_t kPerLine = 9;     // numbers per line after the first 7 columns
constexpr std::size_t kNameWidth = 30;  // A30

std::optional<double> parse_number(const std::string& text) {
  std::string t = text;
  for (auto& c : t)
    if (c == 'D' || c == 'd') c = 'E';  // Fortran double-precision exponent
  return parse_finite_number(t);
}

std::string columns(std::size_t field_index) {
  return fmt::format("columns {}-{}", field_index * kField + 1, field_index * kField + kField);
}

class C81Parser {
 public:
  C81Parser(std::istream& in, std::string source) : source_(std::move(source)) {
    std::string l;
    while (std::getline(in, l)) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      lines_.push_back(l);
    }
  }

  AirfoilTable parse(const AirfoilReadOptions& options) {
    if (lines_.empty()) fail(0, "file", "a C81 airfoil table (header line first)", "an empty file");
    const std::string& h = lines_[0];
    for (std::size_t i = 0; i < lines_.size(); ++i)
      if (lines_[i].find('\t') != std::string::npos)
        fail(static_cast<int>(i + 1), "file", "fixed columns without tab characters (C81 is column-based)",
             "a tab character");
    const std::string name = trim_blanks(h.substr(0, std::min(h.size(), kNameWidth)));
    static const char* const kCountNames[6] = {"ML", "NL", "MD", "ND", "MM", "NM"};
    int counts[6] = {};
    for (int k = 0; k < 6; ++k) {
      const std::size_t c0 = kNameWidth + 2 * static_cast<std::size_t>(k);
      const std::string f = c0 < h.size() ? h.substr(c0, 2) : std::string();
      const auto v = parse_number(f);
      if (!v || *v != std::floor(*v) || *v < 1)
        fail(1, "header",
             fmt::format("six 2-column counts ML NL MD ND MM NM in columns 31-42; {} in columns {}-{} "
                         "as a whole number >= 1",
                         kCountNames[k], c0 + 1, c0 + 2),
             f.empty() ? std::string("nothing (line too short)") : "'" + f + "'");
      counts[k] = static_cast<int>(*v);
    }
    if (h.size() > kNameWidth + 12 && !trim_blanks(h.substr(kNameWidth + 12)).empty())
      fail(1, "header", "nothing after column 42", "'" + trim_blanks(h.substr(kNameWidth + 12)) + "'");
    next_ = 1;
    CoefficientGrid cl = block("lift", counts[0], counts[1], "ML", "NL", "");
    CoefficientGrid cd = block("drag", counts[2], counts[3], "MD", "ND", fmt::format("the header says NL = {}", counts[1]));
    CoefficientGrid cm = block("moment", counts[4], counts[5], "MM", "NM", fmt::format("the header says ND = {}", counts[3]));
    for (std::size_t i = next_; i < lines_.size(); ++i)
      if (!trim_blanks(lines_[i]).empty())
        fail(static_cast<int>(i + 1), "file",
             "end of file after the moment table (do the header counts match the data?)",
             "'" + trim_blanks(lines_[i]) + "'");
    return AirfoilTable(name, std::move(cl), std::move(cd), std::move(cm),
                        options.provenance + " (" + source_ + ")", source_, options.coverage);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& where, const std::string& expected,
                         const std::string& found) const {
    throw InputError({{source_, line, where, expected, found}});
  }

  /// Next line, or an error naming what was expected when the file ends.
  const std::string& take(const std::string& where, const std::string& what, const std::string& header_hint) {
    if (next_ >= lines_.size())
      fail(static_cast<int>(lines_.size()), where, what, "end of file (" + header_hint + ")");
    return lines_[next_++];
  }

  /// Reads `n` numbers from fields 1..: 9 per line; the first line's field 0 is handled by the caller.
  /// `line_text` is the current line; `prior` numbers of the same record were already read.
  void read_fields(const std::string& line_text, int line_no, std::size_t count, std::size_t prior,
                   std::size_t total, const std::string& where, const std::string& record,
                   const std::vector<double>* mach, std::vector<double>& out) {
    for (std::size_t k = 1; k <= count; ++k) {
      const std::size_t c0 = k * kField;
      const std::string f = c0 < line_text.size() ? line_text.substr(c0, kField) : std::string();
      if (trim_blanks(f).empty()) {
        fail(line_no, where, fmt::format("{} numbers for {}", total, record),
             fmt::format("{}", prior + k - 1));
      }
      const auto v = parse_number(f);
      if (!v) {
        const std::size_t idx = prior + k - 1;
        const std::string which = mach ? fmt::format(" (the Mach {} value)", (*mach)[idx])
                                       : fmt::format(" (Mach number {} of {})", idx + 1, total);
        fail(line_no, where, fmt::format("a number in {} for {}{}", columns(k), record, which), "'" + trim_blanks(f) + "'");
      }
      out.push_back(*v);
    }
    const std::size_t end = (count + 1) * kField;
    if (line_text.size() > end && !trim_blanks(line_text.substr(end)).empty())
      fail(line_no, where,
           fmt::format("{} numbers for {}{}", total, record,
                       count == kPerLine ? "" : " (nothing after column " + std::to_string(end) + ")"),
           fmt::format("more: extra text '{}' after column {}", trim_blanks(line_text.substr(end)), end));
  }

  /// One of the three tables; `prev_hint` names the previous table's angle count for error messages.
  CoefficientGrid block(const std::string& coeff, int n_mach, int n_alpha, const char* m_name, const char* a_name,
                        const std::string& prev_hint) {
    CoefficientGrid g;
    const std::string where = coeff + " table";
    const std::size_t nm = static_cast<std::size_t>(n_mach);
    const std::string mach_hint = fmt::format("the header says {} = {}", m_name, n_mach);
    const std::string alpha_hint = fmt::format("the header says {} = {}", a_name, n_alpha);
    // Mach numbers: 7 blank columns, then 9 per line.
    std::vector<int> mach_lines;
    for (std::size_t done = 0; done < nm;) {
      const std::size_t count = std::min(kPerLine, nm - done);
      const int line_no = static_cast<int>(next_ + 1);
      const std::string record = fmt::format("the {} Mach-number line", coeff);
      const std::string& l = take(where, fmt::format("{} Mach numbers ({})", n_mach, record), mach_hint);
      const std::string lead = l.substr(0, std::min(l.size(), kField));
      if (!trim_blanks(lead).empty())
        fail(line_no, where, fmt::format("7 blank columns starting {}", record),
             fmt::format("'{}' in columns 1-7{}", trim_blanks(lead),
                         prev_hint.empty() ? std::string()
                                           : " (a row of the previous table? " + prev_hint + ")"));
      read_fields(l, line_no, count, done, nm, where, record, nullptr, g.mach);
      mach_lines.push_back(line_no);
      done += count;
    }
    for (std::size_t j = 1; j < nm; ++j)
      if (!(g.mach[j] > g.mach[j - 1]))
        fail(mach_lines[j / kPerLine], where, fmt::format("strictly increasing {} Mach numbers", coeff),
             fmt::format("{} after {}", g.mach[j], g.mach[j - 1]));
    // Rows: angle in columns 1-7 and up to 9 values, continued on lines of 7 blanks + 9 values.
    for (int r = 0; r < n_alpha; ++r) {
      const int line_no = static_cast<int>(next_ + 1);
      const std::string& l = take(where, fmt::format("the {} row {} of {}", coeff, r + 1, n_alpha), alpha_hint);
      const std::string lead = l.substr(0, std::min(l.size(), kField));
      const auto alpha = parse_number(lead);
      if (!alpha) {
        fail(line_no, where,
             fmt::format("an angle of attack in columns 1-7 for the {} row {} of {} ({})", coeff, r + 1, n_alpha,
                         alpha_hint),
             trim_blanks(lead).empty() ? std::string("blank columns (a Mach-number line? check the header counts)")
                                : "'" + trim_blanks(lead) + "'");
      }
      if (!g.alpha_deg.empty() && !(*alpha > g.alpha_deg.back()))
        fail(line_no, where, fmt::format("angles of attack increasing down the {} table", coeff),
             fmt::format("{} after {}", *alpha, g.alpha_deg.back()));
      g.alpha_deg.push_back(*alpha);
      const std::string record = fmt::format("the {} row at alpha {}", coeff, *alpha);
      std::size_t done = 0;
      std::vector<double> row;
      const std::string* text = &l;
      int text_line = line_no;
      while (true) {
        const std::size_t count = std::min(kPerLine, nm - done);
        read_fields(*text, text_line, count, done, nm, where, record, &g.mach, row);
        done += count;
        if (done >= nm) break;
        text_line = static_cast<int>(next_ + 1);
        text = &take(where, fmt::format("a continuation line of {}", record), mach_hint);
        const std::string cont_lead = text->substr(0, std::min(text->size(), kField));
        if (!trim_blanks(cont_lead).empty())
          fail(text_line, where,
               fmt::format("{} numbers for {} (a continuation line starting with 7 blanks)", nm, record),
               fmt::format("{}, then a new line starting '{}'", done, trim_blanks(cont_lead)));
      }
      g.values.insert(g.values.end(), row.begin(), row.end());
    }
    return g;
  }

  std::string source_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
};

}  // namespace

AirfoilTable read_c81(std::istream& in, const std::string& source, const AirfoilReadOptions& options) {
  C81Parser p(in, source);
  return p.parse(options);
}

AirfoilTable read_c81_file(const std::filesystem::path& path, const AirfoilReadOptions& options) {
  std::ifstream in(path);
  if (!in) throw InputError({{path.string(), 0, "", "a readable C81 airfoil table file", "no such file or it cannot be read"}});
  return read_c81(in, path.string(), options);
}

std::string format_c81_field(double value, int min_decimals) {
  FF_ASSERT(std::isfinite(value), "C81 field must be finite");
  // Shortest form with at least min_decimals that is exact up to double rounding noise, in 6 characters
  // (leaving a blank between fields); else the most digits that fit in 7.
  constexpr double kNoise = 1e-12;
  for (int p = min_decimals; p <= 6; ++p) {
    const std::string s = fmt::format("{:.{}f}", value, p);
    if (s.size() > 6) break;
    if (std::abs(std::strtod(s.c_str(), nullptr) - value) <= kNoise * std::max(1.0, std::abs(value))) return s;
  }
  for (int p = 6; p >= 0; --p) {
    std::string s = fmt::format("{:.{}f}", value, p);
    if (s.size() > kField && (s.rfind("0.", 0) == 0 || s.rfind("-0.", 0) == 0))
      s.erase(s.find('0'), 1);  // ".123456" / "-.12346": Fortran F7.0 reads a bare decimal point
    if (s.size() <= kField) return s;
  }
  return fmt::format("{:.1e}", value);  // e.g. "1.2e+07"
}

void write_c81(std::ostream& out, const AirfoilTable& table) {
  const CoefficientGrid* grids[3] = {&table.cl(), &table.cd(), &table.cm()};
  std::string name = table.name().substr(0, std::min(table.name().size(), kNameWidth));
  out << fmt::format("{:<30}", name);
  for (const auto* g : grids) {
    if (g->mach.size() > 99 || g->alpha_deg.size() > 99)
      throw InputError({{table.source(), 0, table.name(), "at most 99 Mach numbers and 99 angles per C81 table",
                         fmt::format("{} and {}", g->mach.size(), g->alpha_deg.size())}});
    out << fmt::format("{:2d}{:2d}", g->mach.size(), g->alpha_deg.size());
  }
  out << '\n';
  auto field = [](double v) { return fmt::format("{:>7}", format_c81_field(v, 3)); };
  auto angle = [](double v) { return fmt::format("{:>7}", format_c81_field(v, 1)); };
  for (const auto* g : grids) {
    const std::size_t nm = g->mach.size();
    for (std::size_t j = 0; j < nm; ++j) {
      if (j % kPerLine == 0) out << (j == 0 ? "" : "\n") << std::string(kField, ' ');
      out << field(g->mach[j]);
    }
    out << '\n';
    for (std::size_t i = 0; i < g->alpha_deg.size(); ++i) {
      out << angle(g->alpha_deg[i]);
      for (std::size_t j = 0; j < nm; ++j) {
        if (j > 0 && j % kPerLine == 0) out << '\n' << std::string(kField, ' ');
        out << field(g->at(i, j));
      }
      out << '\n';
    }
  }
}

}  // namespace ff::aero
