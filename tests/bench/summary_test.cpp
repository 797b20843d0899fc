// The summary of a sweep's JSON lines (bench/summary.h), from hand-made records.
#include "summary.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "ajar/config/world_file.h"
#include "suite_files.h"
#include "test_text.h"

namespace ajar::bench {
namespace {

using nlohmann::ordered_json;
using test_support::Contains;

ordered_json Record(long id, const std::string& mechanism, bool success, double time_s,
                    double peak_N, ordered_json overrides = ordered_json::object()) {
  return {{"suite", "s"},          {"suite_hash", "00000000000000aa"}, {"suite_episodes", 6},
          {"id", id},              {"group", "g"},      {"world", "w.yaml"},
          {"mechanism", mechanism}, {"controller", "joint"}, {"overrides", overrides},
          {"success", success},    {"time_s", time_s},  {"peak_force_N", peak_N},
          {"perp_force_ratio", 0.5}, {"max_estimate_error_deg", 1.0}};
}

TEST(WilsonIntervalTest, MatchesHandComputedValues) {
  // 8/10: p = 0.8, z^2/n = 0.38415; centre (0.8 + 0.19207) / 1.38415 = 0.71681,
  // half 1.95996 / 1.38415 * sqrt(0.016 + 0.0096037) = 0.22665.
  const Interval eight = WilsonInterval(8, 10);
  EXPECT_NEAR(eight.low, 0.4902, 1e-4);
  EXPECT_NEAR(eight.high, 0.9433, 1e-4);
  // 0/5: [0, z^2/n / (1 + z^2/n)] = [0, 0.76829 / 1.76829].
  const Interval none = WilsonInterval(0, 5);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.4345, 1e-4);
  const Interval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.low, 0.7225, 1e-4);
  EXPECT_LE(all.high, 1.0);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
  const Interval half = WilsonInterval(1, 2);  // symmetric about 1/2
  EXPECT_NEAR(half.low + half.high, 1.0, 1e-12);
  EXPECT_NEAR(half.low, 0.0945, 1e-4);
}

TEST(MedianTest, MiddleValueOrMeanOfTheMiddleTwo) {
  EXPECT_EQ(*Median({3, 1, 2}), 2.0);
  EXPECT_EQ(*Median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(*Median({7}), 7.0);
  EXPECT_FALSE(Median({}).has_value());
}

TEST(SummaryTest, PoolsSeedsPerKeyInIdOrderWhateverTheLineOrder) {
  std::vector<ordered_json> records = {
      Record(3, "sash", false, 5.0, 60),  Record(0, "door", true, 6.0, 20),
      Record(5, "sash", true, 2.0, 55),   Record(1, "door", true, 7.0, 30),
      Record(2, "door", false, 20.0, 90), Record(4, "sash", true, 3.0, 50)};
  const Summary s = Summarize(records);
  EXPECT_EQ(s.suite, "s");
  EXPECT_EQ(s.episodes, 6);
  EXPECT_EQ(s.successes, 4);
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(s.rows[0].mechanism, "door");  // its first episode is id 0
  EXPECT_EQ(s.rows[0].n, 3);
  EXPECT_EQ(s.rows[0].successes, 2);
  EXPECT_EQ(*s.rows[0].median_time_to_open_s, 6.5);  // the two that opened
  EXPECT_EQ(*s.rows[0].median_peak_force_N, 30.0);   // all three
  EXPECT_EQ(*s.rows[1].median_time_to_open_s, 2.5);
  std::reverse(records.begin(), records.end());
  EXPECT_EQ(FormatSummary(Summarize(records)), FormatSummary(s));
}

TEST(SummaryTest, ASettingIsARowOfItsOwn) {
  const Summary s = Summarize({Record(0, "door", true, 6.0, 20, {{"joint.kappa_d_N_per_s", 100}}),
                               Record(1, "door", true, 6.0, 20, {{"joint.kappa_d_N_per_s", 200}})});
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_TRUE(Contains(FormatSummary(s), "joint.kappa_d_N_per_s=200"));
}

TEST(SummaryTest, TheTableAsPrinted) {
  const Summary s = Summarize({Record(0, "door", true, 6.0, 20), Record(1, "door", false, 20.0, 90)});
  EXPECT_EQ(FormatSummary(s),
            "suite s (00000000000000aa): 2 of 6 episodes, 1 opened; medians over a row's episodes "
            "(time to open: over those that opened)\n"
            "group  mechanism  controller  params  n  success  95% interval  time to open  peak force  "
            "perp. ratio  est. error\n"
            "g      door       joint       -       2  1 (50%)         9-91%        6.00 s      55.0 N  "
            "       0.50    1.00 deg\n"
            "worlds: g = w.yaml\n");
  const ordered_json j = SummaryToJson(s);
  EXPECT_EQ(j["rows"][0]["successes"], 1);
  EXPECT_NEAR(j["rows"][0]["ci95_low"].get<double>(), 0.0945, 1e-4);
  EXPECT_EQ(j["rows"][0]["median_time_to_open_s"], 6.0);
  EXPECT_TRUE(Summarize({Record(0, "door", false, 20.0, 90)}).rows[0].median_time_to_open_s == std::nullopt);
  EXPECT_TRUE(SummaryToJson(Summarize({Record(0, "door", false, 20.0, 90)}))["rows"][0]
                  ["median_time_to_open_s"].is_null());
}

TEST(SummaryTest, RefusesAnIdTwiceAnotherSuiteAndForeignLines) {
  const auto error = [](std::vector<ordered_json> records) {
    try {
      Summarize(std::move(records));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_TRUE(Contains(error({Record(0, "door", true, 6, 20), Record(0, "door", true, 6, 20)}),
                       "episode 0 is given twice"));
  ordered_json other = Record(1, "door", true, 6, 20);
  other["suite_hash"] = "00000000000000bb";
  EXPECT_TRUE(Contains(error({Record(0, "door", true, 6, 20), other}), "is of another suite"));
  ordered_json foreign = Record(1, "door", true, 6, 20);
  foreign.erase("peak_force_N");
  EXPECT_TRUE(Contains(error({foreign}), "field 'peak_force_N' is missing"));
}

TEST(JsonLinesTest, ATornLastLineIsLeftOutAndABadWholeLineIsAnError) {
  const std::filesystem::path dir = testing::TestDir();
  const std::string torn = testing::WriteFile(dir / "torn.jsonl", "{\"id\":0}\n{\"id\":1}\n{\"id\":");
  const JsonLines lines = ReadJsonLines(torn);
  EXPECT_EQ(lines.records.size(), 2u);
  EXPECT_TRUE(lines.torn_tail);
  EXPECT_EQ(lines.complete_bytes, 18u);
  const JsonLines whole = ReadJsonLines(testing::WriteFile(dir / "whole.jsonl", "{\"id\":0}\n"));
  EXPECT_FALSE(whole.torn_tail);
  EXPECT_EQ(whole.complete_bytes, 9u);
  const std::string bad = testing::WriteFile(dir / "bad.jsonl", "{\"id\":0}\nnot json\n{\"id\":2}\n");
  try {
    ReadJsonLines(bad);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "bad.jsonl:2: not a JSON object"));
  }
}

}  // namespace
}  // namespace ajar::bench
