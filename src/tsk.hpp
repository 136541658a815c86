// tsk.hpp — embedded-grade Takagi–Sugeno–Kang fuzzy inference.
//
// Header-only C++17: no heap, no exceptions, no RTTI; float, double or the fixed-point
// tsk::q16_16 (tsk/fixed.hpp, for targets without an FPU). Include this one header.
//   tsk::Engine          general engine: N inputs, M outputs, R rules (tsk/engine.hpp)
//   tsk::PartitionEngine fast path for one input and an ordered partition (tsk/partition.hpp)
//   tsk::GridEngine      fast path for two ordered partitions, compiled from an Engine
//   (tsk/grid.hpp) tsk::MamdaniEngine   Mamdani rules with fuzzy consequents and centroid output
//   (tsk/mamdani.hpp) tsk::membership      the membership functions and their formulas
//   (tsk/membership.hpp)
// Do not compile with -ffast-math or -ffinite-math-only: the library's NaN guards need IEEE
// comparisons.
#ifndef TSK_HPP
#define TSK_HPP

#include "tsk/engine.hpp"
#include "tsk/fixed.hpp"
#include "tsk/grid.hpp"
#include "tsk/mamdani.hpp"
#include "tsk/membership.hpp"
#include "tsk/options.hpp"
#include "tsk/partition.hpp"
#include "tsk/status.hpp"
#include "tsk/version.hpp"

#endif  // TSK_HPP
