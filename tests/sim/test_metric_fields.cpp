// The one list of metric names: it covers every member of sim::Metrics, it is what metrics.json
// holds, and lookups by name read the member the name stands for.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sim/metric_fields.hpp"
#include "sim/output.hpp"

namespace {

// A Metrics whose every member holds a different value, so a wrong member pointer shows.
sim::Metrics distinct() {
  sim::Metrics m;
  double v = 1.0;
  for (const sim::MetricField& f : sim::kMetricFields) m.*f.member = (v += 1.0);
  return m;
}

TEST(MetricFields, EveryMemberOfMetricsHasANameAndNamesAreUnique) {
  std::set<std::string> names;
  const sim::Metrics m;
  std::set<const double*> members;  // the address each pointer picks in one object
  for (const sim::MetricField& f : sim::kMetricFields) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_NE(std::string(f.unit), "") << f.name;
    EXPECT_NE(std::string(f.description), "") << f.name;
    members.insert(&(m.*f.member));
  }
  EXPECT_EQ(members.size() * sizeof(double), sizeof(sim::Metrics));
}

TEST(MetricFields, MetricsJsonHoldsExactlyTheTableKeysWithTheMemberValues) {
  const sim::Metrics m = distinct();
  const nlohmann::json j = sim::metrics_json(m);
  EXPECT_EQ(j.size(), std::size(sim::kMetricFields));
  for (const sim::MetricField& f : sim::kMetricFields)
    EXPECT_EQ(j.at(f.name).get<double>(), m.*f.member) << f.name;
  EXPECT_EQ(j.at("settling_time_s"), j.at("settling_time_2pct_s"));
}

TEST(MetricFields, LookupByNameReadsTheNamedMember) {
  sim::Metrics m;
  m.rmse_deg = 0.25;
  m.settling_time_2pct_s = 1.5;
  EXPECT_EQ(sim::metric_value(m, "rmse_deg"), 0.25);
  EXPECT_EQ(sim::metric_value(m, "settling_time_s"), 1.5);
  EXPECT_EQ(sim::find_metric("rmse"), nullptr);
  EXPECT_THROW(sim::metric_field("rmse"), std::logic_error);
}

TEST(MetricFields, SummaryIsTheMeanAndSampleStdOfEachMember) {
  sim::Metrics a, b;
  a.rmse_deg = 1.0;
  b.rmse_deg = 3.0;
  a.overshoot_pct = std::nan("");  // undefined in one trial: the other's value, std 0
  b.overshoot_pct = 2.0;
  const sim::MetricsSummary s = sim::summarise({a, b});
  EXPECT_DOUBLE_EQ(s.mean.rmse_deg, 2.0);
  EXPECT_DOUBLE_EQ(s.std.rmse_deg, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.mean.overshoot_pct, 2.0);
  EXPECT_DOUBLE_EQ(s.std.overshoot_pct, 0.0);
  EXPECT_TRUE(std::isnan(sim::summarise({}).mean.rmse_deg));
}

}  // namespace
