# Header-only Boost.Math supplies the distributions; nothing of the project is needed.
bench_mpi_module(statistics SOURCES
    intervals.cpp box_statistics.cpp kaplan_meier.cpp mann_whitney.cpp fisher_exact.cpp holm.cpp
    ranks.cpp wilcoxon.cpp studentized_range.cpp profiles.cpp
    DEPENDS Boost::headers)
