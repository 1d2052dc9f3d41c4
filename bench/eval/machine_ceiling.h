// What this core can do per cycle, measured, for reading the evaluator's lane-op figures: the
// rate of independent register-to-register vector adds (the compute peak), the cost of a
// divide and a square root in registers (what compiled code would pay), and the per-vector
// cost of one tape instruction's work done memory to memory over a 256-lane register, as the
// interpreter does it, for add, divide and square root. AVX2 (8 lanes) where the CPU has it.
#pragma once

namespace frep::bench {

struct MachineCeiling {
  int lanes = 0;                  // floats per vector register measured
  double registerAddLaneOps = 0;  // lane-ops per cycle, independent adds in registers
  double registerDivCycles = 0;   // cycles per vector, independent divides in registers
  double registerSqrtCycles = 0;  // the same for square roots
  double memoryAddCycles = 0;     // cycles per vector: load, load, add, store
  double memoryDivCycles = 0;     // the same with a divide
  double memorySqrtCycles = 0;    // load, square root, store
  double memoryAddLaneOps() const { return lanes / memoryAddCycles; }
};

// Runs about 0.3 s on one thread; cycles are CPU seconds times clockMHz.
MachineCeiling measureMachineCeiling(double clockMHz);

}  // namespace frep::bench
