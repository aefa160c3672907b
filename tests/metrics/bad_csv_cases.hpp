// Malformed hand-path CSV files, where the error must point and what it must say; shared
// by the reader tests (csv_test.cpp) and the CLI tests (cli_test.cpp).
#pragma once

#include <ostream>
#include <string>

namespace hump::test {

constexpr const char* kGoodRows =
    "0.00,0,0,0\n"
    "0.01,0.001,0,0\n"
    "0.02,0.004,0,0\n"
    "0.03,0.009,0,0\n"
    "0.04,0.016,0,0\n";

struct BadCsv {
  const char* name;
  std::string text;
  int line;
  int column;
  const char* field;
  const char* message_part;  // must appear in what()
};

// Malformed inputs, where the error must point, and what it must say.
inline void PrintTo(const BadCsv& bad, std::ostream* os) { *os << bad.name; }

inline const BadCsv kBadCases[] = {
    {"Empty", "", 1, 1, "header", "empty"},
    {"OnlyComments", "# nothing here\n\n", 2, 1, "header", "no header"},
    {"HeaderOnly", "t,x,y,z\n", 1, 0, "", "found 0 data rows, expected at least 4"},
    {"MissingHeaderColumn", std::string("t,x,y\n") + kGoodRows, 1, 6, "header", "missing `z`"},
    {"ExtraHeaderColumn", std::string("t,x,y,z,w\n") + kGoodRows, 1, 9, "header",
     "extra column `w`"},
    {"WrongHeaderName", std::string("t,x,Y,z\n") + kGoodRows, 1, 5, "header",
     "column 3 is `Y`, expected `y`"},
    {"NoHeader", kGoodRows, 1, 1, "header", "column 1 is `0.00`, expected `t`"},
    {"NonNumeric", "t,x,y,z\n0,0,0,0\n0.1,0,0,0\n0.2,0.1, abc,0\n0.3,0,0,0\n", 4, 10, "y",
     "`abc` is not a number"},
    {"TrailingGarbage", "t,x,y,z\n0,0,0,0\n0.1,0,0,0\n0.2,0.1,0,0m\n0.3,0,0,0\n", 4, 11, "z",
     "`0m` is not a number"},
    {"NaN", "t,x,y,z\n0,0,0,0\n0.1,0,0,0\n0.2,0,0,0\n0.3,0,0,nan\n", 5, 9, "z",
     "`nan` is not finite"},
    {"Infinite", "t,x,y,z\n0,0,0,0\ninf,0,0,0\n0.2,0,0,0\n0.3,0,0,0\n", 3, 1, "t",
     "`inf` is not finite"},
    {"OutOfRange", "t,x,y,z\n0,0,0,0\n0.1,1e999,0,0\n0.2,0,0,0\n0.3,0,0,0\n", 3, 5, "x",
     "out of range"},
    {"EmptyValue", "t,x,y,z\n0,0,0,0\n0.1,,0,0\n0.2,0,0,0\n0.3,0,0,0\n", 3, 5, "x", "empty value"},
    {"MissingField", "t,x,y,z\n0,0,0,0\n0.1,0,0\n0.2,0,0,0\n0.3,0,0,0\n", 3, 8, "z",
     "found 3 fields, expected 4"},
    {"ExtraField", "t,x,y,z\n0,0,0,0\n0.1,0,0,0,7\n0.2,0,0,0\n0.3,0,0,0\n", 3, 11, "row",
     "extra field `7`"},
    {"RepeatedTime", "t,x,y,z\n0,0,0,0\n0.1,0,0,0\n0.2,0,0,0\n\n0.2,0,0,0\n0.3,0,0,0\n", 6, 1, "t",
     "t = 0.2 s is not after t = 0.2 s on line 4"},
    {"DecreasingTime", "t,x,y,z\n0,0,0,0\n0.1,0,0,0\n0.05,0,0,0\n0.3,0,0,0\n", 4, 1, "t",
     "expected strictly increasing"},
    {"TooFewRows", "t,x,y,z\n0,0,0,0\n0.1,0,0,0\n0.2,0,0,0\n", 4, 0, "",
     "found 3 data rows, expected at least 4"},
};

}  // namespace hump::test
