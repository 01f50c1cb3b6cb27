# The stage-design report: results file -> report.md, report.html, charts (gnuplot subprocess).
fracopt_module(report
  SOURCES document.cpp gnuplot.cpp charts.cpp sections.cpp report_input.cpp report.cpp
    fidelity_chart.cpp sweep_charts.cpp sweep_report.cpp surrogate_report.cpp stage_comparison.cpp
  DEPS fracopt_optimize fracopt_field fracopt_sim fracopt_io fracopt_design)
