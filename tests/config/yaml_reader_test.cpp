// The one checked reader (sim/config/yaml_reader.h): each accessor with a good value, and with a
// bad one whose ConfigError names the file, line, field, the value that came and what was
// expected, in its accessors and in what().
#include "ajar/config/yaml_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace ajar::config {
namespace {

// Line numbers below are of this text.
constexpr const char* kText =
    "number: 2.5\n"                                   // 1
    "big: 7\n"                                        // 2
    "count: 3\n"                                      // 3
    "half: 2.5\n"                                     // 4
    "name: door\n"                                    // 5
    "empty: ''\n"                                     // 6
    "flag: true\n"                                    // 7
    "word: yes\n"                                     // 8
    "seed: 18446744073709551615\n"                    // 9
    "bad_seed: -1\n"                                  // 10
    "point: [1, 2, 3]\n"                              // 11
    "pair: [1, 2]\n"                                  // 12
    "zero: [0, 0, 0]\n"                               // 13
    "list: [1, 2.5]\n"                                // 14
    "angle_deg: 90\n"                                 // 15
    "angles_rad: [0.5, 1]\n"                          // 16
    "pose: {xyz_m: [1, 0, 0], rpy_deg: [0, 0, 90]}\n"  // 17
    "map: {a: 1}\n"                                   // 18
    "items:\n"                                        // 19
    "  - {a: 1}\n"                                    // 20
    "  - 5\n"                                         // 21
    "choices: [x, y]\n"                               // 22
    "one: x\n"                                        // 23
    "grid:\n"                                         // 24
    "  b: 1\n"                                        // 25
    "  a: 2\n"                                        // 26
    "section:\n"                                      // 27
    "  max_cone_deg: 400\n"                           // 28
    "  inner: {k: 1}\n"                               // 29
    "not_finite: .nan\n"                              // 30
    "nothing: []\n";                                  // 31

YamlMap Top() { return YamlMap(ParseYaml(kText, "test.yaml"), "test.yaml", ""); }

// The ConfigError `read` throws.
ConfigError ErrorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError";
  return ConfigError("none");
}

// Every part of the error, and what() made of them: "test.yaml:<line>: field '<field>': <what>".
void ExpectError(const ConfigError& e, int line, const std::string& field, const std::string& value,
                 const std::string& expected, const std::string& what) {
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.field(), field) << e.what();
  EXPECT_EQ(e.value(), value) << e.what();
  EXPECT_EQ(e.expected(), expected) << e.what();
  EXPECT_EQ(std::string(e.what()),
            "test.yaml:" + std::to_string(line) + ": field '" + field + "': " + what);
  EXPECT_EQ(e.message(), "field '" + field + "': " + what);
}

TEST(YamlReaderTest, Number) {
  YamlMap top = Top();
  EXPECT_EQ(top.Number("number", 0, 5), 2.5);
  ExpectError(ErrorOf([&] { top.Number("big", 0, 5); }), 2, "big", "7", "in [0, 5]",
              "value 7 is out of range, expected in [0, 5]");
  ExpectError(ErrorOf([&] { top.Number("big", 8); }), 2, "big", "7", ">= 8",
              "value 7 is out of range, expected >= 8");
  ExpectError(ErrorOf([&] { top.Number("name"); }), 5, "name", "door", "a number",
              "expected a number, got 'door'");
  ExpectError(ErrorOf([&] { top.Number("not_finite"); }), 30, "not_finite", ".nan",
              "a finite number", "expected a finite number, got '.nan'");
  ExpectError(ErrorOf([&] { top.Number("map"); }), 18, "map", "a mapping", "a number",
              "expected a number, got a mapping");
}

TEST(YamlReaderTest, AMissingFieldIsPlacedAtItsMapping) {
  YamlMap top = Top();
  ExpectError(ErrorOf([&] { top.Number("absent"); }), 1, "absent", "", "a value (required)",
              "missing (required)");
  YamlMap section = top.Map("section");
  ExpectError(ErrorOf([&] { section.String("absent"); }), 28, "section.absent", "",
              "a value (required)", "missing (required)");
}

TEST(YamlReaderTest, Integer) {
  YamlMap top = Top();
  EXPECT_EQ(top.Integer("count", 1, 10), 3);
  ExpectError(ErrorOf([&] { top.Integer("half", 0, 10); }), 4, "half", "2.5", "a whole number",
              "expected a whole number, got '2.5'");
  ExpectError(ErrorOf([&] { top.Integer("count", 4, 10); }), 3, "count", "3", "in [4, 10]",
              "value 3 is out of range, expected in [4, 10]");
}

TEST(YamlReaderTest, String) {
  YamlMap top = Top();
  EXPECT_EQ(top.String("name"), "door");
  ExpectError(ErrorOf([&] { top.String("empty"); }), 6, "empty", "", "a non-empty string",
              "expected a non-empty string, got ''");
  ExpectError(ErrorOf([&] { top.String("list"); }), 14, "list", "a list", "a non-empty string",
              "expected a non-empty string, got a list");
}

TEST(YamlReaderTest, Boolean) {
  YamlMap top = Top();
  EXPECT_TRUE(top.Boolean("flag"));
  ExpectError(ErrorOf([&] { top.Boolean("word"); }), 8, "word", "yes", "true or false",
              "expected true or false, got 'yes'");
}

TEST(YamlReaderTest, Seed) {
  YamlMap top = Top();
  EXPECT_EQ(top.Seed("seed"), 18446744073709551615ull);
  const std::string expected = "a seed of decimal digits in [0, 18446744073709551615]";
  ExpectError(ErrorOf([&] { top.Seed("bad_seed"); }), 10, "bad_seed", "-1", expected,
              "expected " + expected + ", got '-1'");
  EXPECT_EQ(ParseSeed("007"), 7u);
  EXPECT_FALSE(ParseSeed("18446744073709551616"));
  EXPECT_FALSE(ParseSeed(" 1"));
}

TEST(YamlReaderTest, Vectors) {
  YamlMap top = Top();
  EXPECT_EQ(top.Vector3("point"), Eigen::Vector3d(1, 2, 3));
  ExpectError(ErrorOf([&] { top.Vector3("pair"); }), 12, "pair", "a list", "a list of 3 numbers",
              "expected a list of 3 numbers, got a list of 2");
  ExpectError(ErrorOf([&] { top.Vector3("point", 0, 2); }), 11, "point[2]", "3", "in [0, 2]",
              "value 3 is out of range, expected in [0, 2]");
  EXPECT_EQ(top.UnitVector3("point"), Eigen::Vector3d(1, 2, 3).normalized());
  ExpectError(ErrorOf([&] { top.UnitVector3("zero"); }), 13, "zero", "[0, 0, 0]",
              "a non-zero direction", "expected a non-zero direction, got [0, 0, 0]");
  EXPECT_EQ(top.Numbers("list"), (std::vector<double>{1, 2.5}));
  ExpectError(ErrorOf([&] { top.Numbers("name"); }), 5, "name", "door", "a list of numbers",
              "expected a list of numbers, got 'door'");
}

TEST(YamlReaderTest, AnglesCarryTheirUnit) {
  YamlMap top = Top();
  EXPECT_NEAR(top.Angle("angle"), M_PI / 2, 1e-15);
  EXPECT_EQ(top.Angles("angles"), (std::vector<double>{0.5, 1}));
  ExpectError(ErrorOf([&] { top.Angle("angle", 0, 1); }), 15, "angle_deg", "90",
              "in [0, 57.2958]", "value 90 is out of range, expected in [0, 57.2958]");
  ExpectError(ErrorOf([&] { top.Angle("tilt"); }), 1, "tilt_deg", "", "a value (required)",
              "missing (required; or 'tilt_rad')");
  ExpectError(ErrorOf([&] { top.Angle("name"); }), 5, "name", "door",
              "'name_deg' or 'name_rad'", "an angle needs its unit: write 'name_deg' or 'name_rad'");
}

TEST(YamlReaderTest, Pose) {
  YamlMap top = Top();
  const Eigen::Isometry3d X = top.Pose("pose");
  EXPECT_EQ(X.translation(), Eigen::Vector3d(1, 0, 0));
  EXPECT_LT((X.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  ExpectError(ErrorOf([&] { top.Pose("map"); }), 18, "map.xyz_m", "", "a value (required)",
              "missing (required)");
}

TEST(YamlReaderTest, MappingsAndLists) {
  YamlMap top = Top();
  EXPECT_EQ(top.Map("map").Integer("a", 0, 1), 1);
  ExpectError(ErrorOf([&] { top.Map("name"); }), 5, "name", "door", "a mapping of fields",
              "expected a mapping of fields, got 'door'");
  ExpectError(ErrorOf([&] { top.List("items"); }), 21, "items[1]", "5", "a mapping of fields",
              "expected a mapping of fields, got '5'");
  ExpectError(ErrorOf([&] { top.List("name"); }), 5, "name", "door", "a list",
              "expected a list, got 'door'");
  EXPECT_TRUE(top.List("nothing").empty());
}

TEST(YamlReaderTest, FinishRejectsAFieldNotRead) {
  YamlMap section = Top().Map("section");
  section.Angle("max_cone");
  ExpectError(ErrorOf([&] { section.Finish(); }), 29, "section.inner", "inner",
              "a field this section knows", "unknown field");
  section.Map("inner").Number("k");
  section.Finish();
}

TEST(YamlReaderTest, OptionalScalarOrListAndEntries) {
  YamlMap top = Top();
  EXPECT_FALSE(top.Find("absent"));
  EXPECT_FALSE(top.Has("absent"));
  ASSERT_TRUE(top.Find("name"));
  EXPECT_EQ(top.Find("name")->String(), "door");
  const std::vector<YamlValue> two = top.ScalarOrList("choices");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].field(), "choices[1]");
  EXPECT_EQ(two[1].String(), "y");
  const std::vector<YamlValue> one = top.ScalarOrList("one");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].field(), "one");
  ExpectError(ErrorOf([&] { top.ScalarOrList("nothing"); }), 31, "nothing", "a list",
              "a non-empty list", "expected a non-empty list, got a list");
  // In the file's order, each under its own path.
  YamlMap grid = top.Map("grid");
  const auto entries = grid.Entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].first, "b");
  EXPECT_EQ(entries[0].second.field(), "grid.b");
  EXPECT_EQ(entries[1].second.line(), 26);
  grid.Finish();  // all read
}

TEST(YamlReaderTest, AValueFailsAtItsLine) {
  YamlMap top = Top();
  const YamlValue item = top.ScalarOrList("choices")[0];
  ExpectError(ErrorOf([&] { item.Fail("not this one"); }), 22, "choices[0]", "x", "",
              "not this one");
  ExpectError(ErrorOf([&] { top.Value("map").Scalar("a parameter value"); }), 18, "map",
              "a mapping", "a parameter value", "expected a parameter value, got a mapping");
  ExpectError(ErrorOf([&] { top.Value("name").Items(); }), 5, "name", "door",
              "a non-empty list", "expected a non-empty list, got 'door'");
}

// A struct's Validate() problem, named by the struct's field, is placed at the file's: a path
// below the mapping, a field in rad the file gives in deg, the value as the file writes it.
TEST(YamlReaderTest, CheckPlacesAStructsProblemAtTheFilesField) {
  YamlMap top = Top();
  top.Check(std::nullopt);  // nothing wrong: nothing happens
  ExpectError(ErrorOf([&] {
                top.Check(ConfigProblem{"section.max_cone_rad", "6.98132", "a value in (0, pi]", ""});
              }),
              28, "section.max_cone_deg", "400", "a value in (0, pi]",
              "expected a value in (0, pi], got 400");
  ExpectError(ErrorOf([&] {
                top.Map("section").Check(ConfigProblem{"inner.k", "1", "> 1", ""});
              }),
              29, "section.inner.k", "1", "> 1", "expected > 1, got 1");
  // A field the file does not have: at the deepest part it has (the line naming `section`),
  // named as the struct names it.
  ExpectError(ErrorOf([&] {
                top.Check(ConfigProblem{"section.gone.k", "0", "> 0", ""});
              }),
              27, "section.gone.k", "0", "> 0", "expected > 0, got 0");
  ExpectError(ErrorOf([&] { top.Map("section").FailHere("the whole of it"); }), 28, "section",
              "", "", "the whole of it");
  ExpectError(ErrorOf([&] { top.Fail("name", "not a door"); }), 5, "name", "door", "",
              "not a door");
}

TEST(YamlReaderTest, FilesThatCannotBeRead) {
  const ConfigError missing = ErrorOf([] { LoadYamlFile("/nonexistent/ajar.yaml"); });
  EXPECT_EQ(missing.file(), "/nonexistent/ajar.yaml");
  EXPECT_EQ(missing.line(), 0);
  EXPECT_EQ(missing.expected(), "a readable file");
  EXPECT_STREQ(missing.what(), "/nonexistent/ajar.yaml: cannot open file");
  const ConfigError syntax = ErrorOf([] { ParseYaml("a: 1\nb: [1\n", "text.yaml"); });
  EXPECT_EQ(syntax.file(), "text.yaml");
  EXPECT_GE(syntax.line(), 2);
  EXPECT_EQ(syntax.expected(), "valid YAML");
  EXPECT_NE(std::string(syntax.what()).find("text.yaml:" + std::to_string(syntax.line()) +
                                            ": not valid YAML: "),
            std::string::npos)
      << syntax.what();
  ExpectError(ErrorOf([] { YamlMap(ParseYaml("[1, 2]", "test.yaml"), "test.yaml", ""); }), 1,
              "<top>", "a list", "a mapping of fields", "expected a mapping of fields, got a list");
}

}  // namespace
}  // namespace ajar::config
