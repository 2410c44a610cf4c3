// A shared library without bench_mpi's plugin entry point, for the plugin loader's tests.

extern "C" int bench_mpi_not_a_plugin() { return 0; }
