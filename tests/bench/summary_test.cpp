// The summary of a sweep's JSON lines (bench/summary.h), from hand-made records.
#include "summary.h"

#include <gtest/gtest.h>

#include <sstream>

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
          {"p99_force_N", 0.9 * peak_N}, {"perp_force_ratio", 0.5},
          {"mean_perp_force_N", 2.0},    {"max_estimate_error_deg", 1.0}};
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
  EXPECT_EQ(*s.rows[0].Median("time_s"), 6.5);  // the two that opened
  EXPECT_EQ(*s.rows[0].Median("peak_force_N"), 30.0);   // all three
  EXPECT_EQ(*s.rows[1].Median("time_s"), 2.5);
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
  SummaryOptions no_worst;
  no_worst.worst = 0;
  const Summary s =
      Summarize({Record(0, "door", true, 6.0, 20), Record(1, "door", false, 20.0, 90)}, no_worst);
  EXPECT_EQ(FormatSummary(s),
            "suite s (00000000000000aa): 2 of 6 episodes, 1 opened; medians over a row's episodes "
            "(time to open: over those that opened)\n"
            "group  mechanism  controller  params  n  success  95% interval  time to open  peak force  "
            "p99 force  perp. ratio  across  est. error\n"
            "g      door       joint       -       2  1 (50%)         9-91%        6.00 s      55.0 N  "
            "   49.5 N         0.50  2.00 N    1.00 deg\n"
            "worlds: g = w.yaml\n");
  const ordered_json j = SummaryToJson(s);
  EXPECT_EQ(j["by"], "mechanism");
  EXPECT_EQ(j["rows"][0]["successes"], 1);
  EXPECT_NEAR(j["rows"][0]["ci95_low"].get<double>(), 0.0945, 1e-4);
  EXPECT_EQ(j["rows"][0]["median_time_to_open_s"], 6.0);
  EXPECT_TRUE(Summarize({Record(0, "door", false, 20.0, 90)}).rows[0].Median("time_s") == std::nullopt);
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

// Issue 22: random mechanisms pool by kind and setting. SyntheticRandomSweep(10): mechanisms 0-9
// of kinds side-door, flap-door, drawer, sash, crank, side-door, ...; mechanism 0 fails
// everywhere, the cranks fail at window 1000.
TEST(PooledSummaryTest, RandomMechanismsPoolByKindAndSettingInTheSuitesOrder) {
  const Summary s = Summarize(testing::SyntheticRandomSweep(10));
  EXPECT_EQ(s.by_header, "kind");
  ASSERT_EQ(s.rows.size(), 30u);  // 5 kinds x 6 settings
  const SummaryRow& first = s.rows[0];
  EXPECT_EQ(first.mechanism, "side-door");
  EXPECT_EQ(first.overrides.dump(), R"({"estimator.window_size":10,"joint.kappa_d_N_per_s":200})");
  EXPECT_EQ(first.n, 2);  // mechanisms 0 and 5
  EXPECT_EQ(first.mechanisms, 2);
  EXPECT_EQ(first.successes, 1);
  EXPECT_NEAR(first.ci95.low, 0.0945, 1e-4);  // Wilson's 1 of 2 (WilsonIntervalTest)
  EXPECT_NEAR(first.ci95.high, 0.9055, 1e-4);
  EXPECT_DOUBLE_EQ(*first.Median("time_s"), 2.05);        // mechanism 5 alone opened
  EXPECT_NEAR(*first.Median("peak_force_N"), 29.08, 1e-9);  // 28.08 (r 0.101), 30.08 (r 0.126)
  EXPECT_EQ(first.limited, 2);
  EXPECT_EQ(first.over_limit, 0);
  EXPECT_EQ(s.rows[1].overrides["joint.kappa_d_N_per_s"], 400);  // the last path fastest
  EXPECT_EQ(s.rows[6].mechanism, "flap-door");
  const SummaryRow& crank_slow = s.rows[4 * 6 + 4];  // crank, window 1000, kappa 200
  EXPECT_EQ(crank_slow.mechanism, "crank");
  EXPECT_EQ(crank_slow.overrides["estimator.window_size"], 1000);
  EXPECT_EQ(crank_slow.successes, 0);
  EXPECT_FALSE(crank_slow.Median("time_s").has_value());
  EXPECT_EQ(s.failure_reasons.at("time-limit"), 10);  // 6 of mechanism 0, 2 cranks x 2
}

TEST(PooledSummaryTest, ThreeHundredMechanismsTimesSixSettingsAreThirtyRows) {
  const Summary s = Summarize(testing::SyntheticRandomSweep(300));
  EXPECT_EQ(s.episodes, 1800);
  ASSERT_EQ(s.rows.size(), 30u);
  for (const SummaryRow& row : s.rows) EXPECT_EQ(row.n, 60) << row.mechanism;
  const std::string text = FormatSummary(s);
  const std::string table = text.substr(0, text.find("\nworst episodes"));
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 33);  // title, header, 30 rows, worlds
  // The peak, 20 + 80 r (+ 10 at kappa 400), passes 110 % of the 60 N limit from r = 0.45 m at
  // kappa 400 (r = 0.101 + 0.005 (k mod 91) >= 0.451 m: k mod 91 >= 70), never at kappa 200 (at
  // most 64.1 N). Of the side-doors k = 0, 5, ..., 295: 70, 75, 80, 85, 90, 165, 170, 175, 180,
  // 255, 260, 265, 270.
  EXPECT_TRUE(Contains(table, "> 1.1 limit"));
  EXPECT_EQ(s.rows[0].over_limit, 0);
  int side_doors_over = 0;  // side-doors k = 0, 5, ..., 295 with k mod 91 >= 70
  for (int k = 0; k < 300; k += 5) side_doors_over += k % 91 >= 70 ? 1 : 0;
  EXPECT_EQ(s.rows[1].over_limit, side_doors_over);
  EXPECT_EQ(side_doors_over, 13);
}

TEST(PooledSummaryTest, ByMechanismKeepsARowPerMechanism) {
  SummaryOptions options;
  options.by = {{"mechanism", std::nullopt}};
  const Summary s = Summarize(testing::SyntheticRandomSweep(10), options);
  EXPECT_EQ(s.by_header, "mechanism");
  ASSERT_EQ(s.rows.size(), 60u);
  EXPECT_EQ(s.rows[0].mechanism, "random_0");
  EXPECT_EQ(s.rows[6].mechanism, "random_1");
}

TEST(PooledSummaryTest, BinsOrderByValueAndNameTheirRange) {
  std::vector<ordered_json> records;
  const ordered_json setting = {{"joint.kappa_d_N_per_s", 200}};
  records.push_back(testing::RandomRecord(0, 3, 0, 0, 0.45, setting, true, 3, 30, 1));
  records.push_back(testing::RandomRecord(1, 3, 1, 0, 0.32, setting, false, 10, 70, 2));
  records.push_back(testing::RandomRecord(2, 3, 2, 2, 0.0, setting, true, 2, 10, 0));
  SummaryOptions options;
  std::string error;
  options.by = *ParsePoolKeys("kind,handle_radius_m:0.1", &error);
  const Summary s = Summarize(records, options);
  EXPECT_EQ(s.by_header, "kind, handle_radius_m");
  ASSERT_EQ(s.rows.size(), 3u);
  EXPECT_EQ(s.rows[0].mechanism, "side-door, handle_radius_m 0.3-0.4");  // 0.32 before 0.45
  EXPECT_EQ(s.rows[0].over_limit, 1);                                    // 70 N > 66 N
  EXPECT_EQ(s.rows[1].mechanism, "side-door, handle_radius_m 0.4-0.5");
  EXPECT_EQ(s.rows[2].mechanism, "drawer, handle_radius_m 0-0.1");
  // A drawn value (mass: the line's `perturbed`, as it ran) and a dotted path work alike.
  options.by = *ParsePoolKeys("mass_kg:1", &error);
  EXPECT_EQ(Summarize(records, options).rows[0].mechanism, "mass_kg 2-3");
  options.by = *ParsePoolKeys("random_mechanism.drawn.required_force_N:10", &error);
  EXPECT_EQ(Summarize(records, options).rows[0].mechanism,
            "random_mechanism.drawn.required_force_N 10-20");
  // A world's mechanism is its own kind.
  options.by = *ParsePoolKeys("kind", &error);
  EXPECT_EQ(Summarize({Record(0, "door", true, 6.0, 20)}, options).rows[0].mechanism, "door");
}

TEST(PooledSummaryTest, PoolKeysAreCheckedWhenReadAndAgainstTheLines) {
  std::string error;
  EXPECT_FALSE(ParsePoolKeys("", &error));
  EXPECT_FALSE(ParsePoolKeys("kind,,variant", &error));
  EXPECT_TRUE(Contains(error, "expected FIELD or FIELD:WIDTH"));
  EXPECT_FALSE(ParsePoolKeys("handle_radius_m:0", &error));
  EXPECT_TRUE(Contains(error, "the bin width of 'handle_radius_m' must be a number > 0, got '0'"));
  EXPECT_FALSE(ParsePoolKeys("handle_radius_m:wide", &error));
  EXPECT_FALSE(ParsePoolKeys("kind,kind", &error));
  EXPECT_TRUE(Contains(error, "'kind' is given twice"));
  SummaryOptions options;
  options.by = *ParsePoolKeys("no_such_field:1", &error);
  try {
    Summarize(testing::SyntheticRandomSweep(2), options);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.what(), "--by no_such_field: no episode's line has a field"));
  }
  options.by = *ParsePoolKeys("variant:1", &error);
  EXPECT_THROW(Summarize(testing::SyntheticRandomSweep(2), options), ConfigError);
}

TEST(PooledSummaryTest, WorstEpisodesNameTheCommandThatRunsThemAgain) {
  const Summary s = Summarize(testing::SyntheticRandomSweep(10));
  ASSERT_EQ(s.worst.size(), 3u);
  const auto ids = [](const WorstList& list) {
    std::vector<long> out;
    for (const WorstEpisode& w : list.episodes) out.push_back(w.id);
    return out;
  };
  // Peak: mechanism 9 (r 0.146) at kappa 400, 41.68 N, in id order among equals.
  EXPECT_EQ(ids(s.worst[0]), (std::vector<long>{55, 57, 59}));
  EXPECT_EQ(ids(s.worst[1]), (std::vector<long>{54, 55, 56}));  // 2.09 s, the longest to open
  EXPECT_EQ(ids(s.worst[2]), (std::vector<long>{0, 1, 2}));     // the first failures
  const WorstEpisode& w = s.worst[0].episodes[0];
  EXPECT_EQ(w.command,
            "ajar run --world /nonexistent/worlds/default.yaml --random-mechanism 9 --start grasped "
            "--controller joint --set estimator.window_size=10 --set joint.kappa_d_N_per_s=400 "
            "--seed 1055");
  EXPECT_EQ(w.note, "");
  EXPECT_EQ(w.what, "group 'random', random_9 (crank, made up), estimator.window_size=10, "
                    "joint.kappa_d_N_per_s=400");
  EXPECT_EQ(w.outcome, "peak 41.7 N (limit 60 N), opened in 2.09 s, est. error 0.25 deg");
  const std::string text = FormatSummary(s);
  EXPECT_TRUE(Contains(text, "\nworst episodes (each with the command that runs it again):\n"
                             "  largest peak force:\n    episode 55, group 'random'"));
  EXPECT_TRUE(Contains(text, "  failures: 10 (time-limit 10)\n    episode 0,"));

  // Values that ran perturbed from the draw are set again; a plugin's controller is noted.
  ordered_json r = testing::SyntheticRandomSweep(1)[0];
  r["perturbed"]["mass_kg"] = 2.5;
  r["controller"] = "my_pull";
  r["world_file"] = "/no where/w.yaml";
  std::string note;
  EXPECT_EQ(RerunCommand(r, "./ajar", &note),
            "./ajar run --world '/no where/w.yaml' --random-mechanism 0 --start grasped "
            "--set estimator.window_size=10 --set joint.kappa_d_N_per_s=200 "
            "--perturbed mass_kg=2.5 --seed 1000");
  EXPECT_EQ(note, "controller 'my_pull' is a plugin's: add --controller-plugin LIB");
  // A world's mechanism: every non-zero value (a perturbation leaves a zero as it is).
  ordered_json named = Record(4, "door", true, 6.0, 20);
  named["world_file"] = "/w.yaml";
  named["sensor_seed"] = 7;
  named["perturbed"] = {{"mass_kg", 3.25}, {"damping", 0.0}, {"friction", 0.5}};
  EXPECT_EQ(RerunCommand(named, "ajar", &note),
            "ajar run --world /w.yaml --mechanism door --start grasped --controller joint "
            "--perturbed mass_kg=3.25 --perturbed friction=0.5 --seed 7");
  named.erase("world_file");
  EXPECT_EQ(RerunCommand(named, "ajar", &note), "");
  EXPECT_TRUE(Contains(note, "no world_file"));
}

TEST(JsonLinesTest, ATornLastLineIsLeftOutAndABadWholeLineIsSkippedWithItsNumber) {
  const std::filesystem::path dir = testing::TestDir();
  const std::string torn = testing::WriteFile(dir / "torn.jsonl", "{\"id\":0}\n{\"id\":1}\n{\"id\":");
  const JsonLines lines = ReadJsonLines(torn);
  EXPECT_EQ(lines.records.size(), 2u);
  EXPECT_TRUE(lines.torn_tail);
  EXPECT_EQ(lines.complete_bytes, 18u);
  const JsonLines whole = ReadJsonLines(testing::WriteFile(dir / "whole.jsonl", "{\"id\":0}\n"));
  EXPECT_FALSE(whole.torn_tail);
  EXPECT_EQ(whole.complete_bytes, 9u);
  const std::string bad = testing::WriteFile(
      dir / "bad.jsonl", "{\"id\":0}\nnot json\n{\"id\":2}\n[3]\n\x01\xff{\"id\n{\"id\":5}\n");
  const JsonLines read = ReadJsonLines(bad);
  EXPECT_EQ(read.bad_lines, (std::vector<long>{2, 4, 5}));
  EXPECT_EQ(read.line_numbers, (std::vector<long>{1, 3, 6}));
  ASSERT_EQ(read.records.size(), 3u);
  EXPECT_EQ(read.records[2]["id"], 5);
  EXPECT_FALSE(read.torn_tail);
  // The sweep's reader names each and says how many it left out.
  std::ostringstream warnings;
  EXPECT_EQ(ReadSweepRecords({bad, torn}, "ajar summary", warnings).size(), 5u);
  EXPECT_TRUE(Contains(warnings.str(), "bad.jsonl:2: not a JSON object (a line of ajar bench): skipped"));
  EXPECT_TRUE(Contains(warnings.str(), "bad.jsonl:5: not a JSON object"));
  EXPECT_TRUE(Contains(warnings.str(), "torn.jsonl: its last line is incomplete"));
  EXPECT_TRUE(Contains(warnings.str(), "ajar summary: 3 corrupt lines skipped; the table is of the other 5 episodes"))
      << warnings.str();
}

// Seeds are written as strings (schema 2, exact above 2^53); lines of schema 1 hold numbers. Both
// give the same rerun command.
TEST(SummaryTest, SeedsAreReadAsStringsAndAsNumbers) {
  ordered_json r = Record(4, "door", true, 6.0, 20);
  r["world_file"] = "/w.yaml";
  r["sensor_seed"] = 18446744073709551557ull;
  std::string note;
  const std::string from_number = RerunCommand(r, "ajar", &note);
  r["sensor_seed"] = "18446744073709551557";
  EXPECT_EQ(RerunCommand(r, "ajar", &note), from_number);
  EXPECT_TRUE(Contains(from_number, "--seed 18446744073709551557")) << from_number;
}

}  // namespace
}  // namespace ajar::bench
