// Each example configuration types its wing and blade tables once: no two tables under examples/ (or in one
// file, except YAML aliases of one table) hold the same stiffness column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

namespace fs = std::filesystem;

namespace {

struct Table {
  std::string where;  ///< file and key path
  YAML::Node node;
  std::vector<double> gj;
};

void collect(const YAML::Node& n, const std::string& where, std::vector<Table>& out) {
  if (n.IsMap()) {
    const YAML::Node cols = n["columns"], rows = n["rows"];  // absent keys: invalid nodes, tested before use
    if (cols && rows && cols.IsSequence() && rows.IsSequence()) {
      for (std::size_t c = 0; c < cols.size(); ++c) {
        if (!cols[c].IsScalar() || cols[c].Scalar() != "gj") continue;
        Table t{where, n, {}};
        for (const auto& row : n["rows"])
          if (row.IsSequence() && row.size() > c) t.gj.push_back(row[c].as<double>());
        out.push_back(t);
      }
      return;
    }
    for (const auto& kv : n) collect(kv.second, where + "." + kv.first.as<std::string>(), out);
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) collect(n[i], where + "[" + std::to_string(i) + "]", out);
  }
}

/// Pairs of tables typed twice (same gj column, at least two rows, not one node reached through an alias).
std::vector<std::string> typed_twice(const fs::path& dir) {
  std::vector<Table> tables;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".yaml") collect(YAML::LoadFile(e.path().string()), e.path().string() + ":", tables);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < tables.size(); ++i)
    for (std::size_t j = i + 1; j < tables.size(); ++j)
      if (tables[i].gj.size() >= 2 && tables[i].gj == tables[j].gj && !tables[i].node.is(tables[j].node))
        out.push_back(tables[i].where + " and " + tables[j].where);
  return out;
}

}  // namespace

TEST(ExamplesTypedOnce, NoWingOrBladeTableAppearsTwice) {
  for (const auto& pair : typed_twice(FEATHERFOLD_EXAMPLES_DIR))
    ADD_FAILURE() << "one table typed twice: " << pair << " (keep it in aircraft.yaml; alias it there)";
}

TEST(ExamplesTypedOnce, TheCheckFindsACopyAndAcceptsAnAlias) {
  const fs::path dir = fs::temp_directory_path() / "featherfold_typed_once_probe";
  fs::create_directories(dir);
  const char* table = "{columns: [span, gj], rows: [[0, 2.0e5], [1, 1.0e5]]}";
  std::ofstream(dir / "a.yaml") << "wing:\n  sections: &w " << table << "\nfolding:\n  sections: *w\n";
  EXPECT_TRUE(typed_twice(dir).empty());
  std::ofstream(dir / "b.yaml") << "wing:\n  sections: " << table << "\n";
  EXPECT_EQ(typed_twice(dir).size(), 2u);  // b's table against a's table node (reached twice through the alias)
  fs::remove_all(dir);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
