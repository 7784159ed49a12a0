# Whole-body-sized QP (60 variables, 36 equalities, 100 inequalities), cold and warm.
mindstep_add_benchmark(qp_dense_qp_solver_bench
  SOURCES dense_qp_solver_bench.cc
  LIBS mindstep_qp)
