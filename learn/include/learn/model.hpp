// learn/model.hpp — a learned TSK as the project's one fuzzy model type.
//
// The model has the consequent inputs in order (e, de, ie: the order the TSK controller feeds
// them), one term per premise term named <input><t> (e0, e1, …), one rule per grid cell
// "if e is e<i> and de is de<j> then <output> is r<i>_<j>" with the product conjunction, and
// one Linear term per rule and output with the rule's consequent. Written as FLL or FIS it
// flies as controller.model, and fuzzylite and Octave evaluate it as learn::predict does.
#ifndef LEARN_MODEL_HPP
#define LEARN_MODEL_HPP

#include <string>
#include <vector>

#include "bicopter/interop/model.hpp"
#include "learn/hybrid.hpp"

namespace learn {

struct Variable {
  std::string name;
  double min = 0.0, max = 100.0;
};

/// `inputs` names every consequent input with its Range (the premise inputs' Ranges are the
/// partition's); consequent-only inputs get no terms.
bicopter::interop::Model to_model(const Learned& l, const std::vector<Variable>& inputs,
                                  const std::vector<Variable>& outputs, const std::string& name,
                                  const std::string& description);

}  // namespace learn

#endif  // LEARN_MODEL_HPP
