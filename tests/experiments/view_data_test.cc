// The pure parts of `slung view`: frame decimation and the JSON text.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "json_writer.h"
#include "view_data.h"

namespace slung::experiments {
namespace {

TEST(DecimationIndices, KeepsEverySampleWithinTheBudget) {
  EXPECT_EQ(DecimationIndices(4, 5000), (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(DecimationIndices, SpreadsTheBudgetEvenlyAndKeepsBothEnds) {
  EXPECT_EQ(DecimationIndices(11, 3), (std::vector<std::size_t>{0, 5, 10}));
  const std::vector<std::size_t> index = DecimationIndices(10001, 5000);
  ASSERT_EQ(index.size(), 5000u);
  EXPECT_EQ(index.front(), 0u);
  EXPECT_EQ(index.back(), 10000u);
  for (std::size_t k = 1; k < index.size(); ++k) {
    EXPECT_GE(index[k] - index[k - 1], 2u);
    EXPECT_LE(index[k] - index[k - 1], 3u);
  }
}

TEST(DecimationIndices, ABudgetBelowTwoStillKeepsBothEnds) {
  EXPECT_EQ(DecimationIndices(7, 1), (std::vector<std::size_t>{0, 6}));
  EXPECT_EQ(DecimationIndices(1, 5000), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(DecimationIndices(0, 5000).empty());
}

TEST(JsonWriter, SeparatesElementsAndNests) {
  JsonWriter json;
  json.BeginObject().Key("a").Numbers({1.5, 2}).Key("b").BeginArray().BeginObject().EndObject()
      .Null().EndArray().Key("c").String("x").EndObject();
  EXPECT_EQ(json.text(), R"({"a":[1.5,2],"b":[{},null],"c":"x"})");
}

TEST(JsonWriter, NonFiniteNumbersAreNull) {
  JsonWriter json;
  json.Numbers({std::nan(""), std::numeric_limits<double>::infinity(), 0.1}, 6);
  EXPECT_EQ(json.text(), "[null,null,0.1]");
}

TEST(JsonWriter, StringsCannotEndTheScriptElement) {
  JsonWriter json;
  json.String("a</script>\"\\\n");
  EXPECT_EQ(json.text(), "\"a\\u003c/script>\\\"\\\\\\u000a\"");
}

TEST(JsonWriter, SignificantDigits) {
  JsonWriter json;
  json.BeginArray().Number(105.123456789).Number(12.000000001, 9).EndArray();
  EXPECT_EQ(json.text(), "[105.123,12]");
}

}  // namespace
}  // namespace slung::experiments
