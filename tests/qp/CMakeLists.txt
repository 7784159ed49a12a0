# The QP solver against independent reference solvers (active-set enumeration, interior point).
mindstep_add_test(qp_dense_qp_solver_test
  SOURCES dense_qp_solver_test.cc qp_test_problems.cc reference_qp_solvers.cc
  LIBS mindstep_qp
  TIMEOUT 120)

# Own binary: it replaces malloc and friends with counting wrappers.
mindstep_add_test(qp_dense_qp_solver_allocation_test
  SOURCES dense_qp_solver_allocation_test.cc qp_test_problems.cc
  LIBS mindstep_qp mindstep_allocation_counter)

mindstep_add_test(qp_dense_kernels_test
  SOURCES dense_kernels_test.cc
  LIBS mindstep_qp)

mindstep_add_test(qp_types_test
  SOURCES qp_types_test.cc
  LIBS mindstep_qp)
