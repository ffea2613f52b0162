#include "number_format.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace slung {
namespace {

// The formatters FormatNumber replaces: a stream with precision(p), and printf's %.*g.
std::string StreamFormat(double v, int digits) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}
std::string PrintfFormat(double v, int digits) {
  char text[128];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

std::vector<double> Samples() {
  using L = std::numeric_limits<double>;
  std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 0.98, 1.0 / 3.0, 2.0 / 3.0, 0.1, 1e-300,
                           1e300, 123456789012.0, 1e21, 9.999999999e9, 0.5e-4, 5e-5,
                           L::min(), L::denorm_min(), L::max(), L::lowest(), L::epsilon(),
                           L::infinity(), -L::infinity(), M_PI, -M_PI * 1e-7, 60.7, 9.81};
  double x = 1.234567890123456789;
  for (int i = 0; i < 40; ++i, x *= -17.3) v.push_back(x);
  return v;
}

// Equal to the stream and printf formatters for every digit count the code uses (and more).
TEST(NumberFormatTest, EqualsStreamAndPrintf) {
  for (double v : Samples()) {
    for (int digits = 1; digits <= 17; ++digits) {
      EXPECT_EQ(FormatNumber(v, digits), StreamFormat(v, digits)) << v << " " << digits;
      EXPECT_EQ(FormatNumber(v, digits), PrintfFormat(v, digits)) << v << " " << digits;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(FormatNumber(nan), StreamFormat(nan, 10));
  EXPECT_EQ(FormatNumber(-nan), StreamFormat(-nan, 10));
}

TEST(NumberFormatTest, AnalyticValues) {
  EXPECT_EQ(FormatNumber(0.98), "0.98");
  EXPECT_EQ(FormatNumber(1e-300), "1e-300");
  EXPECT_EQ(FormatNumber(-0.0), "-0");
  EXPECT_EQ(FormatNumber(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(FormatNumber(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(FormatNumber(1234567.0, 3), "1.23e+06");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatNumber(2.0, 0), "2");
  EXPECT_EQ(FormatVector(Eigen::Vector3d(5, 5, -3)), "[5, 5, -3]");
  EXPECT_EQ(FormatVector(Eigen::Vector3d(0.1, 0, 1), 17), "[0.10000000000000001, 0, 1]");
}

// 17 digits round-trip every double.
TEST(NumberFormatTest, SeventeenDigitsRoundTrip) {
  for (double v : Samples()) {
    EXPECT_EQ(std::strtod(FormatNumber(v, 17).c_str(), nullptr), v) << FormatNumber(v, 17);
  }
}

// A global locale with digit grouping changes what a stream writes, not FormatNumber.
TEST(NumberFormatTest, IgnoresTheGlobalLocale) {
  struct Grouping : std::numpunct<char> {
    char do_thousands_sep() const override { return '\''; }
    std::string do_grouping() const override { return "\3"; }
  };
  const std::locale previous = std::locale::global(std::locale(std::locale::classic(), new Grouping));
  const std::string stream = StreamFormat(1234567.0, 10);
  const std::string ours = FormatNumber(1234567.0);
  std::locale::global(previous);
  EXPECT_EQ(stream, "1'234'567");
  EXPECT_EQ(ours, "1234567");
}

}  // namespace
}  // namespace slung
