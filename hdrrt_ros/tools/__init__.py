"""Console tools: benchmarks, tables and figures (ROS-free)."""
