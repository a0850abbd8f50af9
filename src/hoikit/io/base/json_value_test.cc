#include "hoikit/io/base/json_value.h"

#include <gtest/gtest.h>

#include <string>

namespace hoikit {
namespace {

using nlohmann::json;

// The error's message and location, for asserting on both.
std::string Where(const std::function<void()>& read) {
  try {
    read();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    return e.where().file + "|" + e.where().field + "|" + e.message();
  }
  ADD_FAILURE() << "no error";
  return {};
}

TEST(JsonValue, ParseErrorsAndOverflowAreBadInputNamingTheFile) {
  EXPECT_EQ(ParseJsonText("[1, 2]", {"a.json"}), json::array({1, 2}));
  EXPECT_NE(Where([] { ParseJsonText("[1, 2", {"a.json"}); }).find("a.json|"),
            std::string::npos);
  const std::string overflow = Where([] { ParseJsonText("[1e999]", {"b.json"}); });
  EXPECT_EQ(overflow.rfind("b.json|", 0), 0u) << overflow;
  EXPECT_NE(overflow.find("not valid JSON"), std::string::npos) << overflow;
}

TEST(JsonValue, TypedGettersNameTheKeyPath) {
  const json j = json::parse(R"({"a": {"n": "x", "i": 1.5, "big": 3000000000,
                                      "list": [1, [2]], "ok": 7, "b": true}})");
  const ErrorLocation top("f.json");
  const ErrorLocation a = JsonKey(top, "a");
  EXPECT_EQ(JsonInteger(JsonMember(j["a"], "ok", a), JsonKey(a, "ok")), 7);
  EXPECT_TRUE(JsonBool(JsonMember(j["a"], "b", a), JsonKey(a, "b")));
  EXPECT_EQ(Where([&] { JsonMember(j["a"], "missing", a); }), "f.json|a.missing|missing");
  EXPECT_NE(Where([&] { JsonDouble(j["a"]["n"], JsonKey(a, "n")); }).find("f.json|a.n|"),
            std::string::npos);
  EXPECT_NE(Where([&] { JsonInteger(j["a"]["i"], JsonKey(a, "i")); }).find("|a.i|"),
            std::string::npos);
  EXPECT_NE(Where([&] { JsonInteger(j["a"]["big"], JsonKey(a, "big")); }).find("outside"),
            std::string::npos);
  const ErrorLocation list = JsonKey(a, "list");
  EXPECT_NE(Where([&] { JsonArray(j["a"]["list"], list, 3); }).find("expected 3"),
            std::string::npos);
  EXPECT_NE(Where([&] { JsonDouble(j["a"]["list"][1], JsonIndex(list, 1)); })
                .find("|a.list[1]|"),
            std::string::npos);
  EXPECT_NE(Where([&] { JsonString(j["a"]["b"], JsonKey(a, "b")); }).find("string"),
            std::string::npos);
  EXPECT_NE(Where([&] { JsonObject(j["a"]["list"], list); }).find("object"),
            std::string::npos);
  EXPECT_NE(Where([&] { JsonBool(j["a"]["ok"], JsonKey(a, "ok")); }).find("true or false"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
