// Splitting a request body and the protocol's number syntax.
#include "hoikit_fw/request.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hoikit::firmware {
namespace {

bool Parse(const std::string& body, Request* request) {
  return ParseRequest(body.data(), body.size(), request);
}

Field F(const std::string& s) { return Field{s.data(), s.size()}; }

TEST(ParseRequest, SplitsSeqVerbAndArguments) {
  Request r;
  const std::string rot = "4 ROT -160 300 1500";  // the fields point into it
  ASSERT_TRUE(Parse(rot, &r));
  EXPECT_EQ(r.seq, 4);
  EXPECT_TRUE(r.verb.Equals("ROT"));
  EXPECT_FALSE(r.verb.Equals("RO"));
  EXPECT_FALSE(r.verb.Equals("ROTX"));
  ASSERT_EQ(r.num_args, 3);
  EXPECT_TRUE(r.args[0].Equals("-160"));
  EXPECT_TRUE(r.args[2].Equals("1500"));
  EXPECT_FALSE(r.too_many_args);
  ASSERT_TRUE(Parse("65535 STATUS", &r));
  EXPECT_EQ(r.seq, 65535);
  EXPECT_EQ(r.num_args, 0);
  const std::string many = "1 X a b c d e f";
  ASSERT_TRUE(Parse(many, &r));
  EXPECT_TRUE(r.too_many_args);
  EXPECT_EQ(r.num_args, kMaxArgs);
}

TEST(ParseRequest, RefusesWhatIsNotSeqVerb) {
  Request r;
  for (const std::string& bad : std::vector<std::string>{
           "", "STATUS", "1", "0 STATUS", "65536 STATUS", "-1 STATUS", "+1 STATUS",
        "01x STATUS", "1  STATUS", " 1 STATUS", "1 STATUS ", "1 ST\tATUS",
        std::string("1 ST\0S", 6), "1 ST\x80S", "99999999999 ID"}) {
    EXPECT_FALSE(Parse(bad, &r)) << bad;
  }
}

TEST(ParseInt, TakesDecimalIntegersInRange) {
  std::int32_t v = 0;
  EXPECT_TRUE(ParseInt(F("-1000000"), -1000000, 1000000, &v));
  EXPECT_EQ(v, -1000000);
  EXPECT_TRUE(ParseInt(F("+7"), 0, 10, &v));
  EXPECT_EQ(v, 7);
  EXPECT_FALSE(ParseInt(F("1000001"), -1000000, 1000000, &v));
  EXPECT_FALSE(ParseInt(F("9999999999"), -2147483647, 2147483647, &v));
  EXPECT_FALSE(ParseInt(F("99999999999"), 0, 10, &v));
  for (const std::string bad : {"", "-", "1.0", "1e3", "0x10", "12a"}) {
    EXPECT_FALSE(ParseInt(F(bad), -100000, 100000, &v)) << bad;
  }
}

TEST(ParseReal, TakesAtMostSixDecimalsAndNoExponent) {
  double v = 0;
  EXPECT_TRUE(ParseReal(F("300"), 0, 500, &v));
  EXPECT_EQ(v, 300.0);
  EXPECT_FALSE(ParseReal(F("12.3456789"), 0, 500, &v));  // 7 decimals
  EXPECT_TRUE(ParseReal(F("12.345678"), 0, 500, &v));
  EXPECT_DOUBLE_EQ(v, 12.345678);
  EXPECT_TRUE(ParseReal(F("-0.5"), -1, 1, &v));
  EXPECT_DOUBLE_EQ(v, -0.5);
  EXPECT_FALSE(ParseReal(F("500.000001"), 0, 500, &v));
  for (const std::string bad :
       {"", ".5", "5.", "1e3", "inf", "nan", "1.2.3", "--1", "1,5", "1234567890"}) {
    EXPECT_FALSE(ParseReal(F(bad), -1e12, 1e12, &v)) << bad;
  }
}

}  // namespace
}  // namespace hoikit::firmware
