// PaperController — the shape of the paper's bicopter controller on an Arduino-class board.
//
// One input (the angle error e in degrees), 15 terms (open shoulders VLN/VLP, 13 triangles
// dense near zero) and one linear rule per term and rotor: u = a_i e + b_i, weighted average.
// The sketch builds the controller once in setup(), prints its control curve, then times one
// evaluation. The numbers are illustrative: this sketch shows the library, not the project's
// designed controller.
#include <Arduino.h>
#include <tsk.hpp>

namespace {

constexpr int kTerms = 15;
// Peaks in degrees; the first and last are the shoulders' inner corners.
const float kPeaks[kTerms] = {-10.0f, -6.0f, -3.0f, -1.5f, -1.0f, -0.5f, -0.25f, 0.0f,
                              0.25f,  0.5f,  1.0f,  1.5f,  3.0f,  6.0f,  10.0f};

tsk::PartitionEngine<float, kTerms, 2> controller;
tsk::Status build_status = tsk::Status::NotValidated;

tsk::Term<float> term(int i) {
  if (i == 0) return tsk::left_shoulder(kPeaks[0], kPeaks[1]);
  if (i == kTerms - 1) return tsk::right_shoulder(kPeaks[kTerms - 2], kPeaks[kTerms - 1]);
  return tsk::triangle(kPeaks[i - 1], kPeaks[i], kPeaks[i + 1]);
}

tsk::Status build() {
  controller.set_input({-30.0f, 30.0f, true});
  // Rotor commands in duty-% of the command window; 50 % if the controller cannot run.
  controller.add_output({tsk::Defuzzifier::WeightedAverage, 50.0f, true, 0.0f, 100.0f});
  controller.add_output({tsk::Defuzzifier::WeightedAverage, 50.0f, true, 0.0f, 100.0f});
  for (int i = 0; i < kTerms; ++i) {
    const tsk::Index t = controller.add_term(term(i));
    // Steep near zero, gentle far out; rotor 1 pushes for positive error, rotor 2 for negative.
    const float gain = 3.0f / (1.0f + 0.3f * (kPeaks[i] < 0 ? -kPeaks[i] : kPeaks[i]));
    controller.set_linear(t, 0, gain, 50.0f);
    controller.set_linear(t, 1, -gain, 50.0f);
  }
  return controller.validate();
}

}  // namespace

void setup() {
  Serial.begin(115200);
  build_status = build();
  Serial.print("build: ");
  Serial.println(tsk::to_string(build_status));
  Serial.println("e_deg u1_pct u2_pct");
  for (int k = -6; k <= 6; ++k) {
    const float e = 5.0f * static_cast<float>(k);
    float u[2] = {};
    controller.evaluate(e, u);
    Serial.print(e);
    Serial.print(' ');
    Serial.print(u[0]);
    Serial.print(' ');
    Serial.println(u[1]);
  }
}

void loop() {
  float u[2] = {};
  const unsigned long start = micros();
  const tsk::Status s = controller.evaluate(0.7f, u);
  const unsigned long took = micros() - start;
  Serial.print("eval_us ");
  Serial.print(took);
  Serial.print(' ');
  Serial.println(tsk::to_string(s));
  delay(1000);
}
