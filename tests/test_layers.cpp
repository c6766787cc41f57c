// Layering of the sources: includes go one way (core <- model <- structure, aero <- rotor, airframe <- data <-
// assembly <- analysis <- study <- io), src/io includes no assembly or analysis header (the types it reads into
// and writes out are in src/data; from study only study/spec.hpp), and calls no analysis or assembly function.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace fs = std::filesystem;

namespace {

const fs::path kSrc = fs::path(FEATHERFOLD_EXAMPLES_DIR) / ".." / "src";

// Rank of each layer; a file may include from its own layer or lower ranks, and never from another layer of
// the same rank (structure and aero are independent).
const std::map<std::string, int> kRank{{"core", 0},     {"model", 1},    {"structure", 2}, {"aero", 2},
                                       {"rotor", 3},    {"airframe", 3}, {"data", 4},      {"assembly", 5},
                                       {"analysis", 6}, {"study", 7},    {"io", 8}};

// Analysis and assembly entry points io must not call.
const std::vector<std::string> kComputations{
    "solve_blade_modes(", "run_blade_modes(",  "run_fan(",         "airframe_modes(",    "airframe_modes_at(",
    "solve_myklestad(",   "solve_rotating_beam_fe(", "run_folding_flutter(", "run_folding_gust(", "solve_k_method(",
    "solve_pk_method(",   "solve_divergence(", "simulate(",        "folding_normal_modes(", "build_folding_structure(",
    "effective_mass(",    "analysis::run(",    "featherstop::run(", "assemble(",         "assembled(",
    "pylon_only_modes(",  "blade_strips(",     "blade_modal_basis(", "airframe_basis(",   "airframe_modal_basis(",
    "remove_rotor_mass(", "windmilling_collective(", "pylon_point_shape(", "featherstop_model(", "folding_model(",
    "rotor_model(",       "airframe_model(",   "standard_atmosphere(", "rotor_airfoils(", "load_factor_trim(",
    "harmonic_analysis(", "run_case(",       "rotor_summary("};

// Calls io still makes (none: the readers only read; an entry that no longer holds fails the test, so the
// list only shrinks).
const std::set<std::pair<std::string, std::string>> kPendingCalls{};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> sources(const fs::path& dir) {
  std::vector<fs::path> v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".hpp" || e.path().extension() == ".cpp") v.push_back(e.path());
  return v;
}

// The project includes of a file ("layer/...hpp").
std::vector<std::string> includes(const fs::path& p) {
  static const std::regex re(R"(#include\s+"([a-z_]+/[^"]+)\")");
  std::vector<std::string> v;
  const std::string text = read(p);
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) v.push_back((*it)[1]);
  return v;
}

std::string layer_of(const std::string& include) { return include.substr(0, include.find('/')); }

}  // namespace

TEST(Layers, IncludesGoOneWay) {
  ASSERT_TRUE(fs::is_directory(kSrc / "io")) << kSrc;
  int checked = 0;
  for (const auto& f : sources(kSrc)) {
    const std::string layer = fs::relative(f, kSrc).begin()->string();
    const std::string rel = fs::relative(f, kSrc).generic_string();
    ASSERT_TRUE(kRank.count(layer)) << "src/" << layer << " has no rank in this test";
    for (const auto& inc : includes(f)) {
      const auto t = layer_of(inc);
      if (!kRank.count(t) || t == layer) continue;
      ++checked;
      EXPECT_LT(kRank.at(t), kRank.at(layer)) << rel << " includes " << inc << ": " << t << " is not below " << layer;
    }
  }
  EXPECT_GT(checked, 50);  // the scan found the project's includes
}

TEST(Layers, IoIncludesNoAssemblyOrAnalysisHeader) {
  int data_includes = 0;
  for (const auto& f : sources(kSrc / "io"))
    for (const auto& inc : includes(f)) {
      const auto t = layer_of(inc);
      EXPECT_NE(t, "assembly") << f << " includes " << inc;
      EXPECT_NE(t, "analysis") << f << " includes " << inc;
      // from study only the study file's data types (io reads a study file into them)
      if (t == "study") {
        EXPECT_EQ(inc, "study/spec.hpp") << f << " includes " << inc << ", not the study data header";
      }
      if (t == "data") ++data_includes;
    }
  EXPECT_GT(data_includes, 5);  // the scan found io's data includes
}

// src/data holds types only: no header there declares an analysis or assembly entry point.
TEST(Layers, DataDeclaresNoComputation) {
  ASSERT_TRUE(fs::is_directory(kSrc / "data")) << kSrc;
  static const std::regex entry(R"(\b(run|simulate|analyse_\w+|assemble|solve_\w+|run_\w+|\w+_model)\s*\()");
  int headers = 0;
  for (const auto& f : sources(kSrc / "data")) {
    if (f.extension() != ".hpp") continue;
    ++headers;
    static const std::regex comment(R"(//[^\n]*)");
    const std::string text = std::regex_replace(read(f), comment, "");  // declarations, not what comments name
    std::smatch m;
    EXPECT_FALSE(std::regex_search(text, m, entry)) << f << " declares " << m.str();
  }
  EXPECT_GT(headers, 5);
}

TEST(Layers, IoCallsNoAnalysis) {
  std::set<std::pair<std::string, std::string>> found;
  for (const auto& f : sources(kSrc / "io")) {
    const std::string text = read(f);
    for (const auto& call : kComputations) {
      // a call, not a declaration or a longer name ending the same way
      static const std::regex word_before(R"([A-Za-z0-9_]$)");
      for (auto pos = text.find(call); pos != std::string::npos; pos = text.find(call, pos + 1)) {
        if (pos > 0 && std::regex_search(text.substr(pos - 1, 1), word_before) && call.find("::") == std::string::npos)
          continue;
        found.insert({f.filename().string(), call});
      }
    }
  }
  for (const auto& fc : found)
    EXPECT_TRUE(kPendingCalls.count(fc)) << "src/io/" << fc.first << " calls " << fc.second;
  for (const auto& p : kPendingCalls) EXPECT_TRUE(found.count(p)) << p.first << " no longer calls " << p.second << ": drop it";
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
