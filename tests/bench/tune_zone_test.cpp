// The pure parts of `ajar tune-zone`: its lists, the summary of a setting and the recommendation.
#include "tune_zone.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ajar::bench {
namespace {

bool Mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ParseNumberListTest, ReadsCommaSeparatedNumbersInOrder) {
  const ParsedList<double> list = ParseNumberList("0.05,0.1, 0.15 ", "--margins", 0, 2, "m");
  EXPECT_EQ(list.error, "");
  EXPECT_EQ(list.values, (std::vector<double>{0.05, 0.1, 0.15}));
  // The range's ends are in it.
  EXPECT_EQ(ParseNumberList("0,2", "--margins", 0, 2, "m").values, (std::vector<double>{0, 2}));
}

TEST(ParseNumberListTest, EveryBadEntryIsNamedWithItsFlag) {
  for (const std::string bad :
       {"abc", "0.1,x", "1e", "nan", "inf", "-0.1", "2.5", "0.1,,0.2", "0.1,", ",0.1", "0x1p-3z"}) {
    const ParsedList<double> list = ParseNumberList(bad, "--margins", 0, 2, "m");
    EXPECT_TRUE(Mentions(list.error,
                         "--margins: expected a comma-separated list of numbers in "
                         "[0, 2] m, got '"))
        << bad << ": " << list.error;
    EXPECT_TRUE(Mentions(list.error, "in '" + bad + "'")) << bad << ": " << list.error;
  }
  EXPECT_EQ(ParseNumberList("0.1,x", "--gains", 0, 10, "m/s").error,
            "--gains: expected a comma-separated list of numbers in [0, 10] m/s, got 'x' in "
            "'0.1,x'");
}

TEST(ParseNumberListTest, AnEmptyListOrARepeatedValueIsAnError) {
  EXPECT_EQ(
      ParseNumberList("", "--gains", 0, 10, "m/s").error,
      "--gains: expected a comma-separated list of numbers in [0, 10] m/s, got an empty list");
  EXPECT_EQ(ParseNumberList(" ", "--gains", 0, 10, "m/s").values.size(), 0u);
  EXPECT_EQ(ParseNumberList("0.3,0.1,0.30", "--gains", 0, 10, "m/s").error,
            "--gains: '0.30' appears twice in '0.3,0.1,0.30'");
}

TEST(ParseNameListTest, ReadsNamesAndRejectsEmptyOrRepeatedOnes) {
  const ParsedList<std::string> list = ParseNameList("cupboard_door, drawer", "--mechanisms");
  EXPECT_EQ(list.error, "");
  EXPECT_EQ(list.values, (std::vector<std::string>{"cupboard_door", "drawer"}));
  EXPECT_EQ(ParseNameList("", "--mechanisms").error,
            "--mechanisms: expected a comma-separated list of names, got none");
  EXPECT_EQ(ParseNameList("door,,drawer", "--mechanisms").error,
            "--mechanisms: expected a comma-separated list of names, got an empty entry in "
            "'door,,drawer'");
  EXPECT_EQ(ParseNameList("door,drawer,door", "--mechanisms").error,
            "--mechanisms: 'door' appears twice in 'door,drawer,door'");
}

sim::EpisodeResult Episode(const std::string& mechanism, bool success, double time_s, double base_m,
                           double zone_m, double travel_m, double joint_deg) {
  sim::EpisodeResult r;
  r.mechanism = mechanism;
  r.success = success;
  r.reason = success ? "target-reached" : "time-limit";
  r.time_s = time_s;
  r.has_base = true;
  r.min_arm_base_distance_m = base_m;
  r.min_arm_zone_distance_m = zone_m;
  r.base_travel_m = travel_m;
  r.min_joint_limit_margin_deg = joint_deg;
  return r;
}

TEST(SummarizeTest, MinimaOverTasksMeansOverTasksAndTimeOverSuccessesOnly) {
  const SettingSummary s =
      Summarize({0.1, 0.3}, {Episode("door", true, 4.0, 0.30, 0.20, 1.0, 50),
                             Episode("drawer", false, 30.0, 0.10, -0.01, 2.0, 40),
                             Episode("sash", true, 6.0, 0.20, 0.05, 0.0, 60)});
  EXPECT_EQ(s.setting.margin_m, 0.1);
  EXPECT_EQ(s.setting.gain_m_per_s, 0.3);
  EXPECT_EQ(s.tasks, 3);
  EXPECT_EQ(s.successes, 2);
  EXPECT_DOUBLE_EQ(s.success_rate(), 2.0 / 3.0);
  EXPECT_EQ(s.min_arm_base_distance_m, 0.10);
  EXPECT_EQ(s.min_arm_zone_distance_m, -0.01);
  EXPECT_DOUBLE_EQ(s.mean_base_travel_m, 1.0);  // (1 + 2 + 0) / 3
  ASSERT_TRUE(s.mean_time_to_open_s.has_value());
  EXPECT_DOUBLE_EQ(*s.mean_time_to_open_s, 5.0);  // (4 + 6) / 2: the failure's 30 s left out
  EXPECT_EQ(s.min_joint_limit_margin_deg, 40);
  EXPECT_EQ(s.failures, "drawer: time-limit");
}

TEST(SummarizeTest, NoSuccessLeavesNoTimeToOpenAndListsEveryFailure) {
  const SettingSummary s = Summarize({0, 0}, {Episode("door", false, 40, 0.0, -0.1, 0.5, 10),
                                              Episode("drawer", false, 30, 0.1, 0.0, 0.5, 20)});
  EXPECT_EQ(s.successes, 0);
  EXPECT_FALSE(s.mean_time_to_open_s.has_value());
  EXPECT_EQ(s.failures, "door: time-limit; drawer: time-limit");
}

SettingSummary Setting(int successes, double clearance_m, double time_s) {
  SettingSummary s;
  s.tasks = 2;
  s.successes = successes;
  s.min_arm_base_distance_m = clearance_m;
  s.min_arm_zone_distance_m = 0.1;
  s.min_joint_limit_margin_deg = 30;
  if (successes > 0) s.mean_time_to_open_s = time_s;
  return s;
}

constexpr SafetyBounds kBounds{0.05, 5.0};

TEST(RecommendTest, TheFastestSettingThatOpensEverythingWithinTheBounds) {
  std::vector<SettingSummary> summaries{
      Setting(2, 0.20, 5.0),   // within the bounds
      Setting(2, 0.04, 3.0),   // faster, but the arm came within 4 cm of the platform
      Setting(1, 0.30, 2.0),   // fastest, but a task failed
      Setting(2, 0.10, 4.5),   // within, faster than the first
      Setting(2, 0.05, 4.8),   // exactly at the clearance: within, but slower
      Setting(2, 0.30, 4.0)};  // the fastest within the clearance, but a joint reached its limit
  summaries[5].min_joint_limit_margin_deg = -0.1;
  EXPECT_EQ(Recommend(summaries, kBounds), 3u);
  // Asking for less clearance admits the 3 s setting; no joint margin, the 4 s one.
  EXPECT_EQ(Recommend(summaries, {0.04, 5.0}), 1u);
  EXPECT_EQ(Recommend(summaries, {0.05, -1.0}), 5u);
  // Asking for more than any setting kept leaves none.
  EXPECT_FALSE(Recommend(summaries, {0.5, 5.0}).has_value());
  EXPECT_FALSE(Recommend(summaries, {0.05, 45.0}).has_value());
}

TEST(RecommendTest, TiesGoToAZoneKeptThenClearanceThenTheWidestMarginAndStrongestField) {
  EXPECT_EQ(
      Recommend({Setting(2, 0.10, 4.0), Setting(2, 0.30, 4.0), Setting(2, 0.20, 4.0)}, kBounds),
      1u);
  // Equally fast and clear (the zone never changed the hand's motion): the wider margin, then the
  // stronger field, unless the arm was inside that zone.
  std::vector<SettingSummary> same(5, Setting(2, 0.3, 4.0));
  same[0].setting = {0.05, 0.6};
  same[1].setting = {0.15, 0.1};
  same[2].setting = {0.15, 0.3};
  same[3].setting = {0.10, 0.6};
  same[4].setting = {0.30, 1.0};
  same[4].min_arm_zone_distance_m = -0.16;  // the arm starts inside a zone that wide
  EXPECT_EQ(Recommend(same, kBounds), 2u);
  // A time shorter by more than kTimeTie_s wins whatever the zone.
  same[0].mean_time_to_open_s = 4.0 - 1e-3;
  EXPECT_EQ(Recommend(same, kBounds), 0u);
  // Exactly equal settings: the earlier.
  EXPECT_EQ(Recommend({Setting(2, 0.3, 4.0), Setting(2, 0.3, 4.0)}, kBounds), 0u);
  EXPECT_FALSE(Recommend({}, kBounds).has_value());
  EXPECT_FALSE(Recommend({Setting(0, 0.3, 0)}, kBounds).has_value());
}

}  // namespace
}  // namespace ajar::bench
