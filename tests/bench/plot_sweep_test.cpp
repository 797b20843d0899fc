// The data side of `ajar plot sweep` (bench/plot_sweep.h): a sweep's groups, their axes and the
// two CSVs the figures are drawn from, from hand-made records.
#include "plot_sweep.h"

#include <gtest/gtest.h>

#include <sstream>

#include "suite_files.h"
#include "test_text.h"

namespace ajar::bench {
namespace {

using nlohmann::ordered_json;
using test_support::Contains;

ordered_json Record(long id, const std::string& group, const std::string& mechanism,
                    const std::string& controller, bool success, ordered_json overrides) {
  return {{"suite", "s"},
          {"suite_hash", "00000000000000aa"},
          {"suite_episodes", 8},
          {"id", id},
          {"group", group},
          {"world", "w.yaml"},
          {"mechanism", mechanism},
          {"controller", controller},
          {"mechanism_type", "revolute"},
          {"handle_radius_m", 0.45},
          {"overrides", overrides},
          {"perturbed", {{"mass_kg", 3.0}, {"damping", 0.2}, {"friction", 0.25},
                         {"spring_stiffness", 0.0}, {"spring_preload", 0.0}}},
          {"success", success},
          {"reason", success ? "target-reached" : "time-limit"},
          {"time_s", 6.5},
          {"peak_force_N", 30.0},
          {"p99_force_N", 28.0},
          {"perp_force_ratio", 0.9},
          {"mean_perp_force_N", 4.0},
          {"max_estimate_error_deg", 1.5}};
}

// Group "grid": two axes (a varies, b varies, c fixed); "line": one axis, two controllers;
// "none": no grid.
std::vector<ordered_json> Records() {
  return {Record(0, "grid", "door", "joint", true, {{"a", 1}, {"b", "x"}, {"c", true}}),
          Record(1, "grid", "door", "joint", false, {{"a", 2}, {"b", "x"}, {"c", true}}),
          Record(2, "grid", "door", "joint", true, {{"a", 1}, {"b", "y"}, {"c", true}}),
          Record(3, "line", "door", "joint", true, {{"k", 100}}),
          Record(4, "line", "door", "follow", false, {{"k", 100}}),
          Record(5, "line", "door", "joint", true, {{"k", 200}}),
          Record(6, "none", "sash", "joint", true, ordered_json::object()),
          Record(7, "none", "sash", "joint", false, ordered_json::object())};
}

TEST(SweepGroupsTest, AxesAreTheGridPathsThatVaryFixedOnesGoToTheTitle) {
  const std::vector<SweepGroup> groups = SweepGroups(Summarize(Records()));
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].name, "grid");
  EXPECT_EQ(groups[0].axes, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(groups[0].fixed, (std::vector<std::string>{"c=true"}));
  EXPECT_FALSE(groups[0].several_controllers);
  EXPECT_EQ(groups[1].axes, (std::vector<std::string>{"k"}));
  EXPECT_TRUE(groups[1].several_controllers);
  EXPECT_TRUE(groups[2].axes.empty());
  EXPECT_TRUE(groups[2].fixed.empty());
}

TEST(SweepGroupsTest, LabelsNameTheControllerWhereAGroupHasSeveralAndAxesBeyondTheSecond) {
  std::vector<ordered_json> records = {
      Record(0, "g", "door", "joint", true, {{"a", 1}, {"b", 1}, {"c", 1}}),
      Record(1, "g", "door", "follow", true, {{"a", 2}, {"b", 2}, {"c", 2}})};
  const Summary summary = Summarize(records);
  const std::vector<SweepGroup> groups = SweepGroups(summary);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(SweepLabel(summary.rows[0], groups[0]), "door / joint, c=1");
  EXPECT_EQ(SweepLabel(summary.rows[1], groups[0]), "door / follow, c=2");
}

TEST(SweepCsvTest, CellsCarryTheAxisValuesAndTheSummaryFigures) {
  const Summary summary = Summarize(Records());
  std::ostringstream out;
  WriteSweepCells(summary, SweepGroups(summary), out);
  const std::string csv = out.str();
  EXPECT_TRUE(Contains(csv, "# group grid: axes=a,b; fixed=c=true\n"));
  EXPECT_TRUE(Contains(csv, "# group none: axes=; fixed=\n"));
  // The door at a=1, b=x: one episode, opened; Wilson's interval of 1/1 is [0.2065, 1].
  EXPECT_TRUE(Contains(csv, "\ngrid,door,door,joint,a,1,b,x,1,1,1,0.206549"));
  EXPECT_TRUE(Contains(csv, "\ngrid,door,door,joint,a,2,b,x,1,0,0,0,"));
  // A failed row has no time to open: its first median is empty (then peak, perp. ratio, error).
  EXPECT_TRUE(Contains(csv, "\ngrid,door,door,joint,a,2,b,x,1,0,0,0,0.793450"));
  EXPECT_TRUE(Contains(csv, ",0,0,1,,30,28,0.9,4,1.5\n"));
  EXPECT_TRUE(Contains(csv, "\nline,door / follow,door,follow,k,100,,,1,0,0,"));
  EXPECT_TRUE(Contains(csv, "\nnone,sash,sash,joint,,,,,2,1,0.5,"));
}

TEST(SweepCsvTest, EpisodesCarryTheMechanismAsItRanInIdOrder) {
  std::vector<ordered_json> records = Records();
  std::swap(records[0], records[7]);
  records[3]["reason"] = "diverged: joint speed, wrist";  // a comma: quoted
  records[5].erase("handle_radius_m");                    // an older line: the field is empty
  const std::vector<SweepGroup> groups = SweepGroups(Summarize(records));
  std::ostringstream out;
  WriteSweepEpisodes(records, groups, out);
  const std::string csv = out.str();
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "id,group,label,mechanism,controller,mechanism_type,success,reason,time_s,"
            "max_estimate_error_deg,peak_force_N,handle_radius_m,mass_kg,damping,friction,"
            "spring_stiffness,spring_preload,kind,variant,force_limit_N,required_force_N,"
            "handle_distance_m,handle_height_m,initial_direction_error_deg,p99_force_N,"
            "perp_force_ratio,mean_perp_force_N");
  // A world's mechanism has no kind, variant or drawn values.
  EXPECT_TRUE(Contains(csv, "\n0,grid,door,door,joint,revolute,1,target-reached,6.5,1.5,30,0.45,3,"
                            "0.2,0.25,0,0,,,,,,,,28,0.9,4\n1,"));
  EXPECT_TRUE(Contains(csv, "\n3,line,door / joint,door,joint,revolute,1,"
                            "\"diverged: joint speed, wrist\",6.5,"));
  EXPECT_TRUE(Contains(csv, "\n5,line,door / joint,door,joint,revolute,1,target-reached,6.5,1.5,30,,3,"));
  EXPECT_TRUE(Contains(csv, "\n7,none,sash,sash,joint,revolute,0,time-limit,"));
}

// Issue 22: a sweep of random mechanisms is drawn pooled per kind; a row per mechanism is split
// over figures of kLabelsPerFigure labels, and the drawn values get a figure of their own.
TEST(SweepFiguresTest, PooledKindsFitOneFigureAndMechanismsAreSplit) {
  const std::vector<ordered_json> records = testing::SyntheticRandomSweep(20);
  const Summary pooled = Summarize(records);
  const std::vector<SweepGroup> groups = SweepGroups(pooled);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].axes, (std::vector<std::string>{"estimator.window_size",
                                                      "joint.kappa_d_N_per_s"}));
  const std::vector<SweepFigure> figures = SweepFigures(pooled, groups, {}, "out", "p", records);
  ASSERT_EQ(figures.size(), 2u);
  EXPECT_EQ(figures[0].png, "out/p_random.png");
  EXPECT_EQ(figures[0].count, 5);  // the five kinds
  EXPECT_FALSE(figures[0].drawn);
  EXPECT_EQ(figures[1].png, "out/p_random_drawn.png");
  EXPECT_TRUE(figures[1].drawn);

  SummaryOptions by_mechanism;
  by_mechanism.by = {{"mechanism", std::nullopt}};
  const Summary each = Summarize(records, by_mechanism);
  const std::vector<SweepFigure> split =
      SweepFigures(each, SweepGroups(each), {}, "out", "p", records);
  ASSERT_EQ(split.size(), 4u);  // 20 labels: 8, 8, 4; then the drawn values
  EXPECT_EQ(split[0].png, "out/p_random.png");
  EXPECT_EQ(split[1].png, "out/p_random_2.png");
  EXPECT_EQ(split[1].first, 8);
  EXPECT_EQ(split[2].png, "out/p_random_3.png");
  EXPECT_EQ(split[2].count, 4);
  EXPECT_TRUE(split[3].drawn);

  // The episodes CSV names each episode's kind, its row's label and its drawn values.
  std::ostringstream out;
  WriteSweepEpisodes(records, groups, out);
  EXPECT_TRUE(Contains(out.str(), "\n7,random,flap-door,random_1,joint,revolute,1,target-reached,"));
  EXPECT_TRUE(Contains(out.str(), ",flap-door,hinge left,60,12.12,"));
}

}  // namespace
}  // namespace ajar::bench
