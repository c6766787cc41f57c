// CSV and JSON result writers.
#include "core/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "core/diagnostics.hpp"

namespace ff {

void CsvTable::add_row(std::vector<Cell> cells) {
  FF_ASSERT(cells.size() == columns_.size(), "CSV row width differs from the header");
  for (std::size_t c = 0; c < cells.size(); ++c)
    FF_ASSERT(std::holds_alternative<std::string>(cells[c]) == columns_[c].is_text, "CSV cell type differs from its column");
  rows_.push_back(std::move(cells));
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

namespace {

__extension__ typedef unsigned __int128 Uint128;

// printf's %.10g of a value 1e-10 <= |x| < 1e10 (not a tie), into buf; returns the end, or nullptr when
// the value is outside that range or its 11th significant digit is an exact tie (the caller then uses
// std::to_chars). x = m 2^-s exactly, so N = round(x 10^p) is the integer part of the exact product
// m 10^p / 2^s and the remainder decides the rounding; the exponent X of %e is 9 - p for the p that puts
// N in [1e9, 1e10) (after the rounding, as printf's).
char* ten_significant_digits(double value, char* buf) {
  static constexpr std::uint64_t kPow10[20] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL,
                                               10000000ULL, 100000000ULL, 1000000000ULL, 10000000000ULL,
                                               100000000000ULL, 1000000000000ULL, 10000000000000ULL,
                                               100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
                                               100000000000000000ULL, 1000000000000000000ULL,
                                               10000000000000000000ULL};
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0 || biased == 0x7ff) return nullptr;  // zero, denormal, inf, nan
  const std::uint64_t m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
  const int s = 1075 - biased;  // |x| = m 2^-s
  // floor(log10 |x|) is floor((biased - 1023) log10 2) or one more.
  int p = 9 - (((biased - 1023) * 78913) >> 18);  // floor(e log10 2) for |e| < 1650
  std::uint64_t n = 0;
  for (int tries = 0;; ++tries) {
    if (tries == 3 || p < 0 || p > 19 || s <= 0 || s >= 128) return nullptr;
    const Uint128 prod = static_cast<Uint128>(m) * kPow10[p];
    const Uint128 rem = prod & ((static_cast<Uint128>(1) << s) - 1), half = static_cast<Uint128>(1) << (s - 1);
    const Uint128 q = prod >> s;
    if (q >= kPow10[10]) {
      --p;
      continue;
    }
    n = static_cast<std::uint64_t>(q);
    if (rem == half) return nullptr;  // an exact tie: printf's rounding mode decides
    if (rem > half) ++n;
    if (n >= kPow10[10]) {
      --p;
      continue;
    }
    if (n < kPow10[9]) {
      ++p;
      continue;
    }
    break;
  }
  static constexpr char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839404142434445464748495051525354"
      "555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";
  char d[10];
  auto halves = [&](std::uint32_t v, char* at) {  // five digits of v < 100000
    at[0] = static_cast<char>('0' + v / 10000);
    const std::uint32_t r = v % 10000, a = r / 100, b = r % 100;
    std::memcpy(at + 1, kPairs + 2 * a, 2);
    std::memcpy(at + 3, kPairs + 2 * b, 2);
  };
  halves(static_cast<std::uint32_t>(n / 100000), d);
  halves(static_cast<std::uint32_t>(n % 100000), d + 5);
  int nd = 10;
  while (nd > 1 && d[nd - 1] == '0') --nd;  // %g drops trailing zeros
  const int X = 9 - p;
  char* o = buf;
  if (bits >> 63) *o++ = '-';
  if (X >= -4) {  // %f with 9 - X decimals (X <= 9 here)
    if (X >= 0) {
      for (int i = 0; i <= X; ++i) *o++ = d[i];
      if (nd > X + 1) {
        *o++ = '.';
        for (int i = X + 1; i < nd; ++i) *o++ = d[i];
      }
    } else {
      *o++ = '0';
      *o++ = '.';
      for (int i = 0; i < -X - 1; ++i) *o++ = '0';
      for (int i = 0; i < nd; ++i) *o++ = d[i];
    }
  } else {  // %e: X in [-10, -5]
    *o++ = d[0];
    if (nd > 1) {
      *o++ = '.';
      for (int i = 1; i < nd; ++i) *o++ = d[i];
    }
    *o++ = 'e';
    *o++ = '-';
    *o++ = static_cast<char>('0' + (-X) / 10);
    *o++ = static_cast<char>('0' + (-X) % 10);
  }
  return o;
}

}  // namespace

void append_csv_number(std::string& out, double value) {
  // printf's %.10g (fmt's "{:.10g}" before: the same bytes, tests/test_output.cpp): written out for the
  // values histories hold (about 200 instructions a number), else std::to_chars with a precision (specified
  // as printf's, about 700); nan and inf print as nan, -nan, inf, -inf either way.
  char buf[32];
  if (value == 0.0) {
    out.append(std::signbit(value) ? "-0" : "0");
    return;
  }
  if (const char* end = ten_significant_digits(value, buf)) {
    out.append(buf, static_cast<std::size_t>(end - buf));
    return;
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 10);
  FF_ASSERT(r.ec == std::errc(), "CSV number does not fit its buffer");
  out.append(buf, r.ptr);
}

std::string CsvTable::header(std::size_t c, const UnitSystem& units) const {
  const auto& col = columns_[c];
  if (col.is_text) return col.name;
  return fmt::format("{} [{}]", col.name, col.fixed_unit.empty() ? units.label(col.dim) : col.fixed_unit);
}

double CsvTable::factor(std::size_t c, const UnitSystem& units) const {
  const auto& col = columns_[c];
  return col.fixed_unit.empty() ? 1.0 / units.to_si_factor(col.dim) : col.fixed_factor;
}

std::string CsvTable::to_string(const UnitSystem& units) const {
  std::string out;
  std::vector<double> f;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    out += fmt::format("{}{}", c == 0 ? "" : ",", csv_field(header(c, units)));
    f.push_back(factor(c, units));
  }
  out += "\n";
  // Formatted in place (no string per cell): about 17 characters per number.
  out.reserve(out.size() + rows_.size() * (columns_.size() * 17 + 1));
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c != 0) out.push_back(',');
      if (const auto* t = std::get_if<std::string>(&row[c])) out += csv_field(*t);
      else append_csv_number(out, std::get<double>(row[c]) * f[c]);
    }
    out.push_back('\n');
  }
  return out;
}

CapturedTable CsvTable::capture(const std::string& file, const UnitSystem& units) const {
  const std::size_t n = columns_.size();
  CapturedTable t{file, {}, {}, std::vector<std::vector<double>>(n), std::vector<std::vector<std::string>>(n)};
  for (std::size_t c = 0; c < n; ++c) {
    t.headers.push_back(header(c, units));
    t.is_text.push_back(columns_[c].is_text);
    const double f = factor(c, units);
    for (const auto& row : rows_) {
      if (const auto* s = std::get_if<std::string>(&row[c]))
        t.texts[c].push_back(*s);
      else
        t.numbers[c].push_back(std::get<double>(row[c]) * f);
    }
  }
  return t;
}

namespace {
thread_local CapturedOutput* active_capture = nullptr;
}  // namespace

ScopedOutputCapture::ScopedOutputCapture(CapturedOutput& into) : previous_(active_capture) { active_capture = &into; }

ScopedOutputCapture::~ScopedOutputCapture() { active_capture = previous_; }

void CsvTable::write(const std::filesystem::path& file, const UnitSystem& units) const {
  write_file(file, to_string(units));
  if (active_capture != nullptr) active_capture->tables.push_back(capture(file.filename().string(), units));
}

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what, int err) {
  throw OutputError(fmt::format("cannot write {}: {}{}", file.string(), what, err != 0 ? std::string(": ") + std::strerror(err) : ""));
}

}  // namespace

void write_file(const std::filesystem::path& file, std::string_view text) {
  namespace fs = std::filesystem;
  if (file.has_parent_path()) ensure_directory(file.parent_path());
  const fs::path tmp = file.parent_path() / fmt::format(".{}.tmp-{}", file.filename().string(), static_cast<long>(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(file, "cannot create the temporary file " + tmp.filename().string(), errno);
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(file, fmt::format("{} of {} bytes written", text.size() - left, text.size()), err);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(file, "closing it failed", err);
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(file, "renaming the temporary file into place failed", err);
  }
}

void write_json(const std::filesystem::path& file, const nlohmann::json& doc) {
  write_file(file, doc.dump(2) + "\n");
  if (active_capture != nullptr) active_capture->documents.emplace_back(file.filename().string(), doc);
}

void ensure_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create output folder " + dir.string() + ": " + ec.message());
  if (!std::filesystem::is_directory(dir, ec)) throw OutputError("output folder " + dir.string() + " is not a folder");
}

void begin_output(const std::filesystem::path& dir) {
  ensure_directory(dir);
  std::error_code ec;
  std::filesystem::remove(dir / "summary.json", ec);
  if (ec) throw OutputError("cannot remove the earlier " + (dir / "summary.json").string() + ": " + ec.message());
}

std::vector<std::filesystem::path> prepare_output_folder(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> created;
  std::error_code ec;
  fs::path norm = dir.lexically_normal();
  if (norm.filename().empty() && norm.has_parent_path()) norm = norm.parent_path();  // "a/b/" -> "a/b"
  // the folders that do not exist yet, outermost first
  for (fs::path p = norm; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    created.insert(created.begin(), p);
    if (p == p.parent_path()) break;
  }
  for (fs::path p = norm; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        throw OutputError(fmt::format("output folder {}: {} is a file, not a folder", dir.string(), p.string()));
      break;
    }
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(fmt::format("cannot create output folder {}: {}", dir.string(), ec.message()));
  const fs::path probe = dir / fmt::format(".featherfold-probe-{}", static_cast<long>(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ec);
    throw OutputError(fmt::format("output folder {} is not writable: {}", dir.string(), std::strerror(err)));
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return created;
}

}  // namespace ff
