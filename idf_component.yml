version: "0.1.0"
description: "Embedded-grade Takagi-Sugeno-Kang fuzzy inference: no heap, no exceptions, float or double."
license: "MIT"
files:
  include:
    - "src/**/*"
    - "CMakeLists.txt"
    - "idf_component.yml"
    - "LICENSE"
    - "README.md"
