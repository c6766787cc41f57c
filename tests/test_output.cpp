// Result tables: text cells with commas, quotes or line breaks written as RFC 4180 quoted fields, so a reader
// splits every row into as many cells as its header.
#include <gtest/gtest.h>

#include <string>

#include "core/output.hpp"
#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;

TEST(CsvOutput, TextCellsWithCommasAndQuotesAreQuotedFields) {
  EXPECT_EQ(csv_field("plain text"), "plain text");
  EXPECT_EQ(csv_field("bracket [1.8, 1.9]"), "\"bracket [1.8, 1.9]\"");
  EXPECT_EQ(csv_field("say \"no\""), "\"say \"\"no\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  CsvTable t({CsvColumn::plain("residual"), CsvColumn::text("reason")});
  t.add_row({1.5, std::string("not evaluable inside the bracket [1.86661, 1.88407]")});
  t.add_row({2.0, std::string("")});
  EXPECT_EQ(t.to_string(*find_unit_system("SI")),
            "residual [-],reason\n1.5,\"not evaluable inside the bracket [1.86661, 1.88407]\"\n2,\n");
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
