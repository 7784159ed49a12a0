#pragma once
// Counting of heap allocations, for tests of the "no allocation in the loop" contracts. A test
// binary that links mindstep_allocation_counter gets the C allocation functions (where operator
// new, Eigen's aligned allocations and the standard containers all end) replaced by counting
// wrappers around glibc's own implementations.

namespace mindstep::test {

/// Counts the allocations made, by any thread, while it is alive.
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  long count() const;
};

}  // namespace mindstep::test
