mindstep_add_benchmark(eeg_bench SOURCES eeg_bench.cc LIBS mindstep_eeg)
