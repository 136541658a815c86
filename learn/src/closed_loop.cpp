#include "learn/closed_loop.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "bicopter/interop/fll.hpp"
#include "tune/optimise.hpp"
#include "tune/spec.hpp"

namespace learn {

namespace {

namespace fs = std::filesystem;

// A directory this refinement creates and removes; nothing else is ever deleted.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "bicopter-learn-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot create a scratch directory in " +
                               fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const char* name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

void write_model(const Learned& l, const std::vector<Variable>& inputs,
                 const std::vector<Variable>& outputs, const std::string& path) {
  const auto text = bicopter::interop::write_fll(to_model(l, inputs, outputs, "candidate", ""));
  if (!text) throw fit::FitError("the candidate model cannot be written: " + text.error.message);
  std::ofstream(path, std::ios::binary) << *text.value;
}

std::vector<fit::Parameter> consequent_parameters(const Learned& l) {
  const std::size_t n = l.inputs;
  std::vector<fit::Parameter> out;
  for (std::size_t o = 0; o < l.consequents.size(); ++o) {
    for (std::size_t j = 0; j < l.consequents[o].size(); ++j) {
      const double c = l.consequents[o][j];
      const bool constant = j % (n + 1) == n;
      const double half = constant ? 10.0 : std::max(0.5 * std::fabs(c), 0.1);
      const std::string name = "output" + std::to_string(o) + ".rule" +
                               std::to_string(j / (n + 1)) +
                               (constant ? ".constant" : ".c" + std::to_string(j % (n + 1)));
      out.push_back({name, c - half, c + half, false, c, "the learned value's box"});
    }
  }
  return out;
}

Learned with_consequents(Learned l, const std::vector<double>& x) {
  std::size_t k = 0;
  for (auto& c : l.consequents)
    for (double& v : c) v = x[k++];
  return l;
}

}  // namespace

std::string profile_text(const std::string& profile_path, const std::string& model_path,
                         const std::vector<std::string>& header) {
  std::error_code ec;
  const fs::path dir = fs::absolute(profile_path, ec).parent_path();
  const fs::path model = fs::absolute(model_path, ec);
  std::string s;
  for (const std::string& h : header) s += "# " + h + "\n";
  s += "[controller]\nkind = \"tsk\"\nmodel = \"" + model.lexically_relative(dir).generic_string() +
       "\"\n";
  return s;
}

ClosedLoop refine_closed_loop(const Learned& learned, const std::vector<Variable>& inputs,
                              const std::vector<Variable>& outputs, const ClosedLoopOptions& o,
                              const fit::Observer& observer) {
  ScratchDir scratch;
  const std::string model = scratch.file("candidate.fll");
  const std::string profile = scratch.file("candidate.toml");
  write_model(learned, inputs, outputs, model);
  std::ofstream(profile, std::ios::binary) << profile_text(profile, model, {});
  const tune::Spec spec = tune::load_spec(o.spec, profile, o.bench);
  const tune::Evaluator evaluator(spec, o.threads);
  fit::Stages stages = tune::stages_of(spec);
  if (o.max_evals > 0) {  // the whole budget: local evaluations only
    stages.max_evals = o.max_evals;
    stages.global_evals = 0;
  }
  ClosedLoop out;
  tune::Evaluation last;
  const fit::Minimum m = fit::minimise(
      consequent_parameters(learned), stages,
      [&](const std::vector<double>& x) {
        write_model(with_consequents(learned, x), inputs, outputs, model);
        last = evaluator.evaluate_profile(profile);
        return last.cost;
      },
      [&](const fit::Step& step) {
        if (step.improved) out.final = last;
        if (step.eval == 0) out.initial = last;
        if (observer) observer(step);
      });
  out.model = with_consequents(learned, m.best);
  out.evals = m.evals;
  out.stop_reasons = m.stop_reasons;
  return out;
}

}  // namespace learn
