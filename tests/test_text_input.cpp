// The text readers of the request layer on the inputs the fuzzers (fuzz/) found them wrong on.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "modjscc/api/text_input.hpp"
#include "modjscc/core/invalid_parameter.hpp"

namespace api = modjscc::api;

TEST(TextInput, ALineOfTheLongestLengthMayEndInCrLf) {
  std::istringstream in("abc\r\nabcd\r\n");
  std::string line;
  EXPECT_TRUE(api::read_line(in, line, 3));
  EXPECT_EQ(line, "abc");
  EXPECT_THROW(api::read_line(in, line, 3), modjscc::parameter_error);
}

TEST(TextInput, AVeryLongFieldIsReadWithoutRecursion) {
  // std::regex matched these with a recursion per character, and overflowed the stack.
  const std::string digits(100000, '1');
  try {
    api::parse_number("x", digits);
    ADD_FAILURE() << "a number beyond the largest double was accepted";
  } catch (const modjscc::parameter_error& error) {  // quoted by its head only
    EXPECT_EQ(std::string(error.what()), "x = '" + digits.substr(0, 60) +
                                             "...' (100000 characters) is beyond the largest "
                                             "double");
  }
  EXPECT_THROW(api::parse_number("x", digits + "x"), modjscc::parameter_error);
  EXPECT_THROW(api::parse_integer("x", digits, 0, 10), modjscc::parameter_error);
  EXPECT_THROW(api::parse_unsigned("x", digits), modjscc::parameter_error);
  EXPECT_EQ(api::parse_unsigned("x", std::string(50000, '0') + "7"), 7u);
}

TEST(TextInput, AGridEndsAtStopWithinItsBounds) {
  // Making STOP inclusive up to rounding once carried the last value to 40.00000001 > 40.
  const std::vector<double> grid = api::parse_grid("x", "0:40:20.000000005", -10, 40);
  ASSERT_EQ(grid.size(), 3u);
  EXPECT_EQ(grid.back(), 40);
}

TEST(TextInput, AGridHasAtMostAMillionValues) {
  EXPECT_EQ(api::parse_grid("x", "1:1000000:1", 0, 1e6).size(), 1000000u);
  EXPECT_THROW(api::parse_grid("x", "0:1000000:1", 0, 1e6), modjscc::parameter_error);
  EXPECT_THROW(api::parse_grid("x", "0:1:0.000001", 0, 1), modjscc::parameter_error);
}
