// The hand-path CSV reader: each malformed input gives an InputError at the right place, and
// the writer's output reads back bit for bit.
#include "hump/io/csv.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "bad_csv_cases.hpp"
#include "hump/io/input_error.hpp"
#include "synthetic_paths.hpp"

namespace hump {
namespace {

using test::BadCsv;

class CsvErrors : public testing::TestWithParam<BadCsv> {};

TEST_P(CsvErrors, ThrowsInputErrorAtTheFaultyField) {
  const BadCsv& bad = GetParam();
  std::istringstream in(bad.text);
  try {
    read_hand_path_csv(in, "bad.csv");
    FAIL() << "no error for " << bad.name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.csv");
    EXPECT_EQ(e.line(), bad.line) << e.what();
    EXPECT_EQ(e.column(), bad.column) << e.what();
    EXPECT_EQ(e.field(), bad.field) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad.message_part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(HandPathCsv, CsvErrors, testing::ValuesIn(test::kBadCases),
                         [](const testing::TestParamInfo<BadCsv>& c) { return c.param.name; });

TEST(CsvReader, MissingFileIsAnInputError) {
  try {
    read_hand_path_csv(std::filesystem::path("/nonexistent/dir/path.csv"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/path.csv: cannot open"),
              std::string::npos)
        << e.what();
  }
}

TEST(CsvReader, DirectoryIsAnInputError) {
  try {
    read_hand_path_csv(std::filesystem::temp_directory_path());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(CsvReader, AcceptsCommentsBlanksSpacesSignsBomAndCrlf) {
  const std::string text =
      "\xEF\xBB\xBF# a hand path\r\n t , x , y , z \r\n\r\n0,0,0,0\r\n+0.1, 1e-3 ,-2E-3,0\r\n"
      "# pause\n0.2,0,0,0\n0.3,0,0,0.5\n";
  std::istringstream in(text);
  const HandPath path = read_hand_path_csv(in, "ok.csv");
  ASSERT_EQ(path.size(), 4);
  EXPECT_EQ(path.t()(1), 0.1);
  EXPECT_EQ(path.position()(0, 1), 1e-3);
  EXPECT_EQ(path.position()(1, 1), -2e-3);
  EXPECT_EQ(path.position()(2, 3), 0.5);
}

TEST(CsvReader, WriterOutputReadsBackExactly) {
  const HandPath path = test::transport_lift(0.1, 1.2, 100.0);
  std::stringstream io;
  write_hand_path_csv(io, path);
  const HandPath back = read_hand_path_csv(io, "roundtrip.csv");
  ASSERT_EQ(back.size(), path.size());
  EXPECT_TRUE(back.t() == path.t());
  EXPECT_TRUE(back.position() == path.position());
}

}  // namespace
}  // namespace hump
