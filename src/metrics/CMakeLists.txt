# Sandbank envelope, pore volume ratio, settling, clusters and transport stages, on plain arrays.
fracopt_module(metrics
  SOURCES settle_tracker.cpp sandbank.cpp clusters.cpp transport_stages.cpp
  DEPS Eigen3::Eigen)
