// The report's parts: Markdown/HTML rendering, SVG charts, the update timing, the computed
// win/lose sentences and the tuning record of a profile.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bicopter/report/document.hpp"
#include "bicopter/report/forced_readings.hpp"
#include "bicopter/report/report.hpp"
#include "bicopter/report/suite.hpp"
#include "bicopter/report/suite_run.hpp"
#include "bicopter/report/svg_chart.hpp"
#include "bicopter/report/tuning_record.hpp"

namespace {

TEST(Document, InlineLinksBoldAndEscaping) {
  EXPECT_EQ(bicopter::inline_html("see [trace.csv](a/trace.csv) & **x < y**"),
            "see <a href=\"a/trace.csv\">trace.csv</a> &amp; <strong>x &lt; y</strong>");
  bicopter::Document d;
  d.heading(2, "track_10");
  d.table({"a", "b|c"}, {{"1", "2"}});
  d.figure("cap", "<svg xmlns=\"http://www.w3.org/2000/svg\"></svg>\n", "figures/f.svg");
  EXPECT_EQ(d.markdown(),
            "## track_10\n\n| a | b\\|c |\n| --- | --- |\n| 1 | 2 |\n\n"
            "![cap](figures/f.svg)\n\n");
  const std::string html = d.html("t");
  EXPECT_NE(html.find("<h2 id=\"track_10\">track_10</h2>"), std::string::npos);
  EXPECT_NE(html.find("<figure>\n<svg"), std::string::npos);  // inline, not an external file
  EXPECT_NE(html.find("<a href=\"figures/f.svg\">"), std::string::npos);
}

TEST(SvgChart, OnePolylinePerUnbrokenRunAndLengthsChecked) {
  bicopter::Chart c{"t", "x", "y", {}};
  c.series.push_back({"a", {0, 1, 2, 3}, {0, 1, std::nan(""), 3}, false});
  const std::string svg = bicopter::render_svg(c);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  std::size_t lines = 0;
  for (std::size_t p = svg.find("<polyline"); p != std::string::npos;
       p = svg.find("<polyline", p + 1))
    ++lines;
  EXPECT_EQ(lines, 2u);  // the NaN splits the line
  c.series.push_back({"b", {0, 1}, {0}, false});
  EXPECT_THROW(bicopter::render_svg(c), std::invalid_argument);
}

sim::Trace duties(const std::vector<double>& u1, const std::vector<double>& u2,
                  const std::vector<int>& forced) {
  sim::Trace t;
  for (std::size_t k = 0; k < u1.size(); ++k) {
    t.t_s.push_back(0.02 * static_cast<double>(k));
    t.reference_deg.push_back(0.0);
    t.theta_est_deg.push_back(0.0);
    t.duty_pct[0].push_back(u1[k]);
    t.duty_pct[1].push_back(u2[k]);
    t.forced.push_back(forced[k]);
  }
  return t;
}

class Constant final : public sim::Controller {
 public:
  const char* name() const noexcept override { return "constant"; }
  void reset() noexcept override {}
  sim::RotorCommand update(double r, double y, double) noexcept override {
    return {{50.0 + r - y, 50.0}};
  }
  sim::ControllerStatus status() const noexcept override { return {}; }
  std::unique_ptr<sim::Controller> clone() const override { return std::make_unique<Constant>(); }
};

TEST(Effort, UpdateTimingIsAPositiveFiniteMedian) {
  const sim::Trace t = duties(std::vector<double>(200, 50.0), std::vector<double>(200, 50.0),
                              std::vector<int>(200, 0));
  const double ns = bicopter::median_update_ns(Constant{}, t, 0.02, 5);
  EXPECT_TRUE(std::isfinite(ns));
  EXPECT_GT(ns, 0.0);
  EXPECT_LT(ns, 1e6);
  EXPECT_TRUE(std::isnan(bicopter::median_update_ns(Constant{}, sim::Trace{}, 0.02)));
}

bicopter::SuiteRun run(const std::string& label, const std::string& kind, double rmse, double os) {
  bicopter::SuiteRun r;
  r.label = label;
  r.kind = kind;
  r.profile = label + ".toml";
  bicopter::ExperimentOutcome o;
  o.spec = bicopter::paper_suite()[1];  // track_10
  o.result.truth.rmse_deg = rmse;
  o.result.truth.iae_deg_s = 1.0;
  o.result.truth.steady_state_error_deg = 0.1;
  o.result.truth.overshoot_pct = os;
  o.result.truth.settling_time_2pct_s = std::nan("");  // undefined: counts as the worst
  o.result.truth.max_abs_error_deg = 0.5;
  o.result.truth.effort_variation_pct = 10.0;
  r.outcomes.push_back(o);
  return r;
}

TEST(Comparison, SentencesAreComputedFromTheNumbers) {
  const std::vector<bicopter::SuiteRun> runs = {run("pid", "pid", 0.3, 1.0),
                                                run("tsk_a", "tsk", 0.2, 2.0)};
  const std::size_t ref = bicopter::pick_reference(runs, "none.toml");
  EXPECT_EQ(ref, 1u);  // the first TSK controller
  const std::string s = bicopter::wins_and_losses(runs, ref, "track_10");
  EXPECT_NE(s.find("tsk_a wins on RMSE (0.2000 vs 0.3000 °, pid)"), std::string::npos) << s;
  EXPECT_NE(s.find("loses on OS (2.000 vs 1.000 %, pid)"), std::string::npos) << s;
  EXPECT_NE(s.find("ties on IAE"), std::string::npos) << s;
  EXPECT_EQ(s.find("ST"), std::string::npos) << s;  // no controller has a value: not judged
  EXPECT_EQ(bicopter::wins_and_losses({runs[1]}, 0, "track_10"), "");  // nothing to compare
}

// A robustness run and its additive twin, with the maximum deviations on the estimate.
bicopter::SuiteRun readings(double override_deg, double additive_deg) {
  bicopter::SuiteRun r;
  for (const auto& [id, dev] : {std::pair<std::string, double>{"robust_x", override_deg},
                                {bicopter::additive_twin("robust_x"), additive_deg}}) {
    bicopter::ExperimentOutcome o;
    o.spec = {id, bicopter::ExperimentKind::Robustness, id};
    o.result.estimate.max_abs_error_deg = dev;
    o.result.truth.max_abs_error_deg = dev + 0.5;
    r.outcomes.push_back(o);
  }
  return r;
}

TEST(ForcedReadings, SaysWhichReadingTheBoundSupports) {
  struct Case {
    double over, add;
    const char* sentence;
  };
  for (const Case& c : {
           Case{12.0, 3.5,
                "supports the **additive** reading: worst maximum deviation on the "
                "estimate 12.00° (override) and 3.50° (additive) against the paper's "
                "3.81°."},
           Case{3.0, 9.0, "supports the **override** reading"},
           Case{3.0, 3.5, "Both readings stay within the paper's bound"},
           Case{46.0, 13.0,
                "Neither reading reaches the paper's bound on this bench; the "
                "additive reading comes closer"},
       }) {
    const bicopter::SuiteRun r = readings(c.over, c.add);
    bicopter::Document d;
    bicopter::add_forced_readings_section(d, {{"tsk on the reference bench", &r}}, 3.81);
    const std::string md = d.markdown();
    EXPECT_NE(md.find("- **tsk on the reference bench**: "), std::string::npos) << md;
    EXPECT_NE(md.find(c.sentence), std::string::npos) << md;
  }
  // One table over every run; a run without an additive twin adds nothing.
  const bicopter::SuiteRun a = readings(12.0, 3.5), b = readings(46.0, 13.0);
  bicopter::SuiteRun alone = readings(12.0, 3.5);
  alone.outcomes.pop_back();
  bicopter::Document d;
  bicopter::add_forced_readings_section(d, {{"a", &a}, {"alone", &alone}, {"b", &b}}, 3.81);
  const std::string md = d.markdown();
  EXPECT_NE(md.find("| a | robust_x | 12.00 | 12.50 | 3.50 | 4.00 | 3.81 |\n"
                    "| b | robust_x | 46.00 | 46.50 | 13.00 | 13.50 | 3.81 |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("alone"), std::string::npos) << md;
  bicopter::Document empty;
  bicopter::add_forced_readings_section(empty, {{"alone", &alone}}, 3.81);
  EXPECT_EQ(empty.markdown(), "");
}

struct RecordCase {
  const char* name;
  const char* text;
  const char* summary;
};

TEST(TuningRecord, ReadFromTheProfileHeader) {
  const RecordCase cases[] = {
      {"tuned",
       "# pid.toml — a controller profile written by `bicopter tune`; do not edit it by hand\n"
       "# command:   bicopter tune tuning/pid.toml --out controllers/pid.toml\n"
       "# spec:      tuning/pid.toml, start profile tuning/pid_start.toml\n"
       "# bench:     reference (built in)\n"
       "# algorithm: GN_CRS2_LM (max_evals 800), then LN_BOBYQA (max_evals 300), seed 1\n"
       "# evals:     844 after the start point (global GN_CRS2_LM: MAXEVAL_REACHED)\n"
       "# cost:      76.37152370738173 (start) -> 42.18117393473058 (tuned), all constraints met\n"
       "\n[controller]\nkind = \"pid\"\n",
       "`bicopter tune tuning/pid.toml` on the reference bench: GN_CRS2_LM (max_evals 800), then "
       "LN_BOBYQA (max_evals 300), seed 1; 844 evaluations; cost 76.37 → 42.18, all constraints "
       "met"},
      {"constraints dropped",
       "# pid.toml — a controller profile written by `bicopter tune`; do not edit it by hand\n"
       "# command:   bicopter tune tuning/pid.toml --bench benches/b.toml --drop-constraint "
       "max_abs_error_deg@robust --drop-constraint stop_contact_s@robust --out p.toml\n"
       "# spec:      tuning/pid.toml, start profile tuning/pid_start.toml\n"
       "# bench:     benches/b.toml\n"
       "# algorithm: LN_BOBYQA (max_evals 300), seed 1\n"
       "# evals:     300 after the start point (local LN_BOBYQA: SUCCESS)\n"
       "# cost:      76.37152370738173 (start) -> 42.18117393473058 (tuned), all constraints met\n"
       "\n[controller]\nkind = \"pid\"\n",
       "`bicopter tune tuning/pid.toml` on benches/b.toml: LN_BOBYQA (max_evals 300), seed 1; 300 "
       "evaluations; cost 76.37 → 42.18, all constraints met; not checked: "
       "max_abs_error_deg@robust, stop_contact_s@robust"},
      {"hand-written", "# paper_tsk.toml — the project's design\n[controller]\nkind = \"tsk\"\n",
       "not tuned by `bicopter tune` (hand-designed settings)"},
      // A header that names the tuner but lost its record lines is not a tuning record.
      {"truncated", "# x.toml — a controller profile written by `bicopter tune`\n[controller]\n",
       "not tuned by `bicopter tune` (hand-designed settings)"},
  };
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tuning_record_test";
  std::filesystem::create_directories(dir);
  for (const RecordCase& c : cases) {
    const std::string path = (dir / (std::string(c.name) + ".toml")).string();
    std::ofstream(path) << c.text;
    const bicopter::TuningRecord r = bicopter::read_tuning_record(path);
    EXPECT_EQ(r.summary(), c.summary) << c.name;
    if (r.tuned) {
      EXPECT_DOUBLE_EQ(r.tuned_cost, 42.18117393473058);
    } else {
      EXPECT_TRUE(std::isnan(r.tuned_cost)) << c.name;
    }
  }
  EXPECT_FALSE(bicopter::read_tuning_record((dir / "missing.toml").string()).tuned);
  std::filesystem::remove_all(dir);
}

// Which bench a profile was tuned on, told apart by the bench file's name.
TEST(TuningRecord, KnowsTheBenchItWasTunedOn) {
  const struct {
    const char* header_bench;  ///< the header's bench line; nullptr = a hand-written profile
    const char* bench_file;    ///< the bench compared on ("" = the built-in reference bench)
    bool tuned_on;
  } cases[] = {
      {"reference (built in)", "", true},
      {"reference (built in)", "/elsewhere/benches/reference.toml", true},
      {"reference (built in)", "benches/paper_rig.toml", false},
      {"benches/paper_rig.toml", "/src/benches/paper_rig.toml", true},
      {"benches/paper_rig.toml", "", false},
      {"benches/paper_rig.toml", "benches/drift/paper_rig_heavy.toml", false},
      {nullptr, "", false},
  };
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "tuning_record_bench_test.toml";
  for (const auto& c : cases) {
    std::ofstream(file)
        << (c.header_bench == nullptr
                ? std::string("# hand-written\n")
                : "# p.toml — a controller profile written by `bicopter tune`\n"
                  "# spec:      tuning/pid.toml, start profile tuning/pid_start.toml\n"
                  "# bench:     " +
                      std::string(c.header_bench) +
                      "\n# evals:     1 after the start point\n"
                      "# cost:      2 (start) -> 1 (tuned), all constraints met\n")
        << "[controller]\nkind = \"pid\"\n";
    EXPECT_EQ(bicopter::read_tuning_record(file.string()).tuned_on(c.bench_file), c.tuned_on)
        << (c.header_bench ? c.header_bench : "hand-written") << " on " << c.bench_file;
  }
  std::filesystem::remove(file);
}

}  // namespace
